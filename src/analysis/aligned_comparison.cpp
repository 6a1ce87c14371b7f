#include "analysis/aligned_comparison.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/hampel_filter.h"
#include "analysis/model_transients.h"
#include "analysis/path_alignment.h"
#include "analysis/prediction_band.h"
#include "analysis/resampling.h"

namespace analysis {

PhaseSegmentation phases_on_times(const PhaseSegmentation& source, std::span<const double> source_times_s,
                                  std::span<const double> target_times_s) {
  PhaseSegmentation out;
  for (double t : target_times_s) {
    const auto it = std::upper_bound(source_times_s.begin(), source_times_s.end(), t + 1e-9);
    const std::size_t i = it == source_times_s.begin() ? 0 : static_cast<std::size_t>(it - source_times_s.begin()) - 1;
    out.labels.push_back(source.labels[i]);
  }
  for (std::size_t i = 0; i < out.labels.size();) {
    std::size_t j = i;
    while (j < out.labels.size() && out.labels[j] == out.labels[i]) ++j;
    out.intervals.push_back({out.labels[i], i, j, target_times_s[i], target_times_s[j - 1]});
    i = j;
  }
  return out;
}

namespace {

// A run starts just before its first contact (the bucket is placed in front of the
// pile), shorter than the detector's leading window. Before contact a simulated force
// is exactly zero, so the record is extended backwards with zero-force samples at the
// first pose: what the detector sees is then what it would have seen had the bucket
// started further away.
Record with_quiet_lead(const Record& simulated, const FirstContactOptions& options) {
  if (simulated.size() < 2) return simulated;
  const double dt = median_time_step_s(simulated);
  const std::size_t extra =
      static_cast<std::size_t>(std::ceil(options.leading_window_s / dt)) + options.min_leading_samples;
  Record out;
  for (std::size_t k = extra; k > 0; --k) out.time_s.push_back(simulated.time_s.front() - static_cast<double>(k) * dt);
  out.time_s.insert(out.time_s.end(), simulated.time_s.begin(), simulated.time_s.end());
  for (Component c : simulated.components()) {
    out.force(c).assign(extra, 0.0);
    out.force(c).insert(out.force(c).end(), simulated.force(c).begin(), simulated.force(c).end());
  }
  if (simulated.has_trajectory()) {
    const auto prepend = [&](std::vector<double>& to, const std::vector<double>& from) {
      to.assign(extra, from.front());
      to.insert(to.end(), from.begin(), from.end());
    };
    prepend(out.x_m, simulated.x_m);
    prepend(out.z_m, simulated.z_m);
    prepend(out.pitch_deg, simulated.pitch_deg);
  }
  return out;
}

}  // namespace

Record realign_simulation(const Record& simulated, const FirstContactOptions& options, std::string* note) {
  try {
    const FirstContact contact = find_first_contact(with_quiet_lead(simulated, options), options);
    Record out = simulated;
    for (double& t : out.time_s) t -= contact.time_s;
    if (note) {
      std::ostringstream text;
      text << "re-zeroed by the force-based contact detector: shifted by " << -contact.time_s << " s";
      *note = text.str();
    }
    return out;
  } catch (const std::invalid_argument& e) {
    if (note) *note = std::string("kept the run's own time 0 (") + e.what() + ")";
    return simulated;
  }
}

AlignedRun align_simulation(const Record& measured, const Record& simulated, const AlignmentOptions& options) {
  AlignedRun out;
  out.record = realign_simulation(simulated, options.preprocess.contact, &out.note);
  if (!options.align_by_path) return out;
  const double contact_shift_s = simulated.time_s.empty() ? 0.0 : simulated.time_s.front() - out.record.time_s.front();
  const std::optional<PathShift> path = best_path_shift(measured, simulated, contact_shift_s);
  if (!path) return out;
  std::ostringstream text;
  if (path->rms_m > options.path_tolerance_m) {
    text << " (not by the path: the paths differ by " << path->rms_m * 1e3 << " mm rms, more than "
         << options.path_tolerance_m * 1e3 << " mm)";
    out.note += text.str();
    return out;
  }
  out.record = simulated;
  for (double& t : out.record.time_s) t -= path->shift_s;
  out.by_path = true;
  text << "aligned by the bucket's path: shifted by " << -path->shift_s << " s (paths differ by " << path->rms_m * 1e3
       << " mm rms over " << path->samples << " samples; the contact detector would have shifted by "
       << -contact_shift_s << " s)";
  out.note = text.str();
  return out;
}

std::vector<double> common_grid(std::span<const Record* const> records, double step_s) {
  double lo = -1e300, hi = 1e300;
  for (const Record* r : records) {
    lo = std::max(lo, r->time_s.front());
    hi = std::min(hi, r->time_s.back());
  }
  std::vector<double> grid;
  // tiny tolerance: a grid point a rounding error outside a record would be dropped
  for (double k = std::ceil(lo / step_s - 1e-9); k * step_s <= hi + 1e-9 * step_s; k += 1.0)
    grid.push_back(std::clamp(k * step_s, lo, hi));
  return grid;
}

namespace {

// The events of one measured record (raw forces on its aligned clock) and of every
// replicate, each filter floored at that record's noise (model_transients.h); the share of
// the replicates' samples their filters replace
struct RecordTransients {
  std::size_t beyond_model = 0;
  double largest_model_transient_N = 0.0;
  double replicate_spike_rate = 0.0;
};
RecordTransients record_transients(const Record& raw, std::span<const double> times_s, const PerComponent& noise_sigma_N,
                                   std::span<const Record> sims, const HampelOptions& base) {
  std::size_t replicate_replaced = 0, replicate_samples = 0;
  std::vector<std::vector<Transient>> measured_transients;
  std::vector<std::vector<std::vector<Transient>>> replicate_transients;
  std::vector<double> noise;
  for (Component c : raw.components()) {
    HampelOptions hampel = base;
    hampel.min_scale_N = noise_sigma_N[static_cast<std::size_t>(c)];
    const std::vector<double>& values = raw.force(c);
    measured_transients.push_back(transients(times_s, values, hampel_filter(values, hampel)));
    replicate_transients.emplace_back();
    for (const Record& s : sims) {
      if (!s.has(c)) continue;
      const HampelResult filtered = hampel_filter(s.force(c), hampel);
      replicate_replaced += filtered.replaced.size();
      replicate_samples += s.size();
      replicate_transients.back().push_back(transients(s.time_s, s.force(c), filtered));
    }
    noise.push_back(hampel.min_scale_N);
  }
  RecordTransients out;
  if (replicate_samples > 0)
    out.replicate_spike_rate = static_cast<double>(replicate_replaced) / static_cast<double>(replicate_samples);
  const ModelTransients beyond = transients_beyond_model(measured_transients, replicate_transients, noise);
  out.beyond_model = beyond.beyond_model;
  out.largest_model_transient_N = beyond.largest_random_transient_N;
  return out;
}

// Record k of a series on the first record's clock: by the bucket's path when both have one
// and they overlay within the tolerance (a series of digs on one prescribed path), else each
// at its own force contact, as preprocessing left it
Record on_reference_clock(const Record& reference, const Record& record, const AlignmentOptions& options,
                          std::string& note) {
  note = "kept at its own force contact";
  if (!options.align_by_path) return record;
  const std::optional<PathShift> path = best_path_shift(reference, record, 0.0);
  if (!path) return record;
  std::ostringstream text;
  if (path->rms_m > options.path_tolerance_m) {
    text << note << " (the paths differ by " << path->rms_m * 1e3 << " mm rms)";
    note = text.str();
    return record;
  }
  Record out = record;
  for (double& t : out.time_s) t -= path->shift_s;
  text << "put on the first record's clock by the bucket's path: shifted by " << -path->shift_s << " s";
  note = text.str();
  return out;
}

}  // namespace

AlignedComparison align_for_comparison(const MeasuredData& measured, std::span<const Record> simulations,
                                       const AlignmentOptions& options) {
  return align_for_comparison(std::span<const MeasuredData>(&measured, 1), simulations, options);
}

AlignedComparison align_for_comparison(std::span<const MeasuredData> series, std::span<const Record> simulations,
                                       const AlignmentOptions& options) {
  if (series.empty()) throw std::invalid_argument("comparison: no measured record");
  if (simulations.empty()) throw std::invalid_argument("comparison: no simulation runs");
  AlignedComparison out;
  out.measured_records = series.size();
  std::vector<PreprocessResult> pres;
  for (const MeasuredData& m : series) {
    pres.push_back(preprocess(m.record, options.preprocess));
    const PreprocessLog& log = pres.back().log;
    if (!log.steps.empty() && log.steps.front().name == "spike removal")
      out.spikes_removed += log.steps.front().samples_affected;
    out.raw_samples += m.record.size() * m.record.components().size();
  }
  const PreprocessResult& pre = pres.front();
  out.log = pre.log;
  // the mean of K records: its noise is theirs over sqrt(K)
  const auto records = static_cast<double>(series.size());
  for (std::size_t ci = 0; ci < 3; ++ci) {
    double square = 0.0;
    for (const PreprocessResult& p : pres) square += p.noise_sigma_N[ci] * p.noise_sigma_N[ci] / records;
    out.noise_sigma_N[ci] = std::sqrt(square / records);
  }
  const PhaseSegmentation full_phases = find_phases(pre.record, options.phases);
  std::vector<Record> on_clock{pre.record};
  for (std::size_t k = 1; k < pres.size(); ++k) {
    std::string note;
    on_clock.push_back(on_reference_clock(pre.record, pres[k].record, options, note));
    out.notes.push_back("measured record " + std::to_string(k + 1) + ": " + note);
  }

  std::vector<Record> sims;
  out.aligned_by_path = options.realign_simulations && options.align_by_path;
  for (std::size_t k = 0; k < simulations.size(); ++k) {
    if (!options.realign_simulations) {
      sims.push_back(simulations[k]);
      continue;
    }
    AlignedRun run = align_simulation(pre.record, simulations[k], options);
    out.notes.push_back("run " + std::to_string(k + 1) + ": " + run.note);
    out.aligned_by_path = out.aligned_by_path && run.by_path;
    sims.push_back(std::move(run.record));
  }
  // spikes beyond the model: the (lower) median over the records of each one's count. A rig's
  // spikes are in every record of it, while a pile's chance transient (about 4 % of records
  // with six replicates) would, counted in any of K records, name spikes K times as often
  std::vector<std::size_t> beyond;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const RecordTransients t = record_transients(series[k].record, on_clock[k].time_s, pres[k].noise_sigma_N, sims,
                                                 options.preprocess.hampel);
    beyond.push_back(t.beyond_model);
    if (k == 0) {
      out.replicate_spike_rate = t.replicate_spike_rate;
      out.largest_model_transient_N = t.largest_model_transient_N;
    }
  }
  const std::size_t median = (beyond.size() - 1) / 2;  // of two records the smaller
  std::nth_element(beyond.begin(), beyond.begin() + static_cast<std::ptrdiff_t>(median), beyond.end());
  out.spikes_beyond_model = beyond[median];
  std::vector<const Record*> all;
  for (const Record& m : on_clock) all.push_back(&m);
  for (const Record& s : sims) all.push_back(&s);
  const double step_s = median_time_step_s(sims.front());
  const std::vector<double> grid = common_grid(all, step_s);
  if (grid.size() < 20)
    throw std::invalid_argument("comparison: the measurement and the runs share only " + std::to_string(grid.size()) +
                                " samples of time");
  // the records' mean, force by force; the first record's trajectory
  out.measured = resample_linear(on_clock.front(), grid);
  if (on_clock.size() > 1) out.measured_series.push_back(out.measured);
  for (std::size_t k = 1; k < on_clock.size(); ++k) {
    const Record& r = out.measured_series.emplace_back(resample_linear(on_clock[k], grid));
    for (Component c : out.measured.components()) {
      if (!r.has(c))
        throw std::invalid_argument("comparison: measured record " + std::to_string(k + 1) + " lacks the " +
                                    std::string(component_name(c)) + " force that the first one has");
      for (std::size_t i = 0; i < grid.size(); ++i) out.measured.force(c)[i] += r.force(c)[i];
    }
  }
  for (Component c : out.measured.components())
    for (double& f : out.measured.force(c)) f /= records;
  for (const Record& s : sims) out.replicates.push_back(resample_linear(s, grid));
  out.band = out.replicates.size() >= 2 ? band_from_replicates(out.replicates, BandKind::prediction, options.band_sigmas,
                                                               out.measured_records)
                                        : band_from_single(out.replicates.front());
  out.phases = phases_on_times(full_phases, pre.record.time_s, grid);
  std::ostringstream text;
  text << "common grid: " << grid.size() << " samples every " << step_s << " s from " << grid.front() << " to "
       << grid.back() << " s; band from " << out.replicates.size() << " replicate run(s)"
       << " (";
  if (out.replicates.size() >= 2)
    text << "mean +- "
         << prediction_factor(out.replicates.size(), gaussian_coverage(options.band_sigmas), out.measured_records)
         << " std: holds the next " << (out.measured_records > 1 ? "mean of " + std::to_string(out.measured_records) + " piles" : std::string("pile"))
         << " as often as +-" << options.band_sigmas << " sigma hold a Gaussian draw)";
  else
    text << "zero width: give replicate runs)";
  if (out.measured_records > 1)
    text << "; the measurement is the mean of " << out.measured_records << " records";
  out.notes.push_back(text.str());
  return out;
}

}  // namespace analysis
