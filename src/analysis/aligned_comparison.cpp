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

AlignedComparison align_for_comparison(const MeasuredData& measured, std::span<const Record> simulations,
                                       const AlignmentOptions& options) {
  if (simulations.empty()) throw std::invalid_argument("comparison: no simulation runs");
  AlignedComparison out;
  PreprocessResult pre = preprocess(measured.record, options.preprocess);
  out.log = pre.log;
  out.noise_sigma_N = pre.noise_sigma_N;
  if (!pre.log.steps.empty() && pre.log.steps.front().name == "spike removal")
    out.spikes_removed = pre.log.steps.front().samples_affected;
  out.raw_samples = measured.record.size() * measured.record.components().size();
  const PhaseSegmentation full_phases = find_phases(pre.record, options.phases);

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
  // the replicates' own transients, each filter floored at the measurement's noise: their
  // share of replaced samples, and their events against the measured ones (model_transients.h),
  // on the measured clock
  std::size_t replicate_replaced = 0, replicate_samples = 0;
  std::vector<std::vector<Transient>> measured_transients;
  std::vector<std::vector<std::vector<Transient>>> replicate_transients;
  std::vector<double> noise;
  for (Component c : measured.record.components()) {
    HampelOptions hampel = options.preprocess.hampel;
    hampel.min_scale_N = pre.noise_sigma_N[static_cast<std::size_t>(c)];
    const std::vector<double>& raw = measured.record.force(c);
    measured_transients.push_back(transients(pre.record.time_s, raw, hampel_filter(raw, hampel)));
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
  if (replicate_samples > 0)
    out.replicate_spike_rate = static_cast<double>(replicate_replaced) / static_cast<double>(replicate_samples);
  const ModelTransients beyond = transients_beyond_model(measured_transients, replicate_transients, noise);
  out.spikes_beyond_model = beyond.beyond_model;
  out.largest_model_transient_N = beyond.largest_random_transient_N;
  std::vector<const Record*> all{&pre.record};
  for (const Record& s : sims) all.push_back(&s);
  const double step_s = median_time_step_s(sims.front());
  const std::vector<double> grid = common_grid(all, step_s);
  if (grid.size() < 20)
    throw std::invalid_argument("comparison: the measurement and the runs share only " + std::to_string(grid.size()) +
                                " samples of time");
  out.measured = resample_linear(pre.record, grid);
  for (const Record& s : sims) out.replicates.push_back(resample_linear(s, grid));
  out.band = out.replicates.size() >= 2 ? band_from_replicates(out.replicates, BandKind::prediction, options.band_sigmas)
                                        : band_from_single(out.replicates.front());
  out.phases = phases_on_times(full_phases, pre.record.time_s, grid);
  std::ostringstream text;
  text << "common grid: " << grid.size() << " samples every " << step_s << " s from " << grid.front() << " to "
       << grid.back() << " s; band from " << out.replicates.size() << " replicate run(s)"
       << " (";
  if (out.replicates.size() >= 2)
    text << "mean +- " << prediction_factor(out.replicates.size(), gaussian_coverage(options.band_sigmas))
         << " std: holds the next pile as often as +-" << options.band_sigmas << " sigma hold a Gaussian draw)";
  else
    text << "zero width: give replicate runs)";
  out.notes.push_back(text.str());
  return out;
}

}  // namespace analysis
