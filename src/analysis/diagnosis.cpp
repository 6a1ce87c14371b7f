#include "analysis/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "analysis/resampling.h"
#include "analysis/pile_scatter.h"
#include "analysis/prediction_band.h"
#include "analysis/response_scatter.h"
#include "analysis/sample_weights.h"

namespace analysis {

double ErrorCell::gain_percent() const {
  return baseline_rmse_N > 0.0 ? 100.0 * (baseline_rmse_N - extended_rmse_N) / baseline_rmse_N : 0.0;
}

std::string separating_measurement(const std::string& effect) {
  static const std::map<std::string, std::string> table = {
      {"particle_size", "a sieve analysis of the gravel (its D50)"},
      {"interface_friction", "a sliding test of the gravel on the bucket's steel (friction angle)"},
      {"rolling_resistance", "the pile's angle of repose (metadata slope_angle_deg)"},
      {"density", "the pile's bulk unit weight (metadata bulk_unit_weight_kN_m3)"},
      {"bucket_geometry", "the bucket's drawings"},
      {"bin_width", "the bin's width between the side plates"},
      {"sensor_offset", "the load cells' reading with the bucket in the air (their zero)"},
      {"sensor_gain", "a calibration of the load cells with a known weight"},
      {"time_lag", "a synchronisation mark recorded by both the force and the trajectory channels"},
      {"spikes", "the raw record"},
  };
  const auto it = table.find(effect);
  return it == table.end() ? "" : it->second;
}

namespace {

// BIC gain of `candidate` over the nested `current`, both scored on the
// candidate's effective sample count (its residuals are the whiter ones; one
// n_eff for both keeps the two scores on one scale)
double rss_delta_bic(const ModelFit& current, const ModelFit& candidate) {
  const double n = candidate.effective_samples;
  return n * std::log(std::max(current.rss, 1e-300) / std::max(candidate.rss, 1e-300)) -
         (candidate.k - current.k) * std::log(n);
}

// The same with the likelihood gain taken from the new parameters' own evidence, the Wald
// statistic sum z^2 (z = |value - baseline| / sigma), which for a nested model is -2 ln of the
// likelihood ratio to first order. For weighted fits: their sigmas carry each parameter's own
// correlation and the pile scatter, while one n_eff for the whole record is set by the dig's
// chaos and undervalues an offset whose evidence is the quiet approach (measured: a 6-sigma
// offset had an RSS-based BIC gain of -2.5).
double wald_delta_bic(const ModelFit& current, const ModelFit& candidate) {
  double z2 = 0.0;
  for (const ParameterEstimate& p : candidate.parameters) {
    const bool known = std::any_of(current.parameters.begin(), current.parameters.end(),
                                   [&](const ParameterEstimate& q) { return q.name == p.name; });
    if (!known) z2 += std::isfinite(p.significance()) ? p.significance() * p.significance() : 0.0;
  }
  return z2 - (candidate.k - current.k) * std::log(candidate.effective_samples);
}

std::string fmt(double v, int digits = 3) {
  std::ostringstream out;
  out.precision(digits);
  out << v;
  return out.str();
}

// the effect's new parameters (the ones it brought into the model)
double new_parameter_significance(const ModelFit& fit, const std::string& effect) {
  double best = 0.0;
  for (const ParameterEstimate& p : fit.parameters)
    if (p.name == effect || p.name.rfind(effect + ".", 0) == 0) best = std::max(best, p.significance());
  return best;
}

const ParameterEstimate* parameter(const ModelFit& fit, const std::string& name) {
  for (const ParameterEstimate& p : fit.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<ErrorCell> error_cells(const Record& measured, const Record& baseline, const Record& extended,
                                   const PhaseSegmentation& phases) {
  const MetricsTable b = compute_metrics(measured, baseline, phases);
  const MetricsTable e = compute_metrics(measured, extended, phases);
  std::vector<ErrorCell> cells;
  auto add = [&](const PhaseMetrics& pb, const PhaseMetrics& pe) {
    for (const ComponentMetrics& m : pb.components)
      if (const ComponentMetrics* n = pe.find(m.component))
        cells.push_back({pb.phase, m.component, m.rmse_N, n->rmse_N});
  };
  add(b.whole, e.whole);
  for (std::size_t k = 0; k < b.phases.size(); ++k) add(b.phases[k], e.phases[k]);
  return cells;
}

// where the step from `before` to `after` closes most of the gap, among the phases
Evidence evidence_of(const Record& measured, const Record& before, const Record& after,
                     const PhaseSegmentation& phases) {
  Evidence best;
  double best_gain = -1e300;
  for (const ErrorCell& cell : error_cells(measured, before, after, phases)) {
    if (!cell.phase) continue;
    const double gain = cell.baseline_rmse_N - cell.extended_rmse_N;
    if (gain <= best_gain) continue;
    best_gain = gain;
    best.phase = cell.phase;
    best.component = cell.component;
    best.rmse_baseline_N = cell.baseline_rmse_N;
    best.rmse_extended_N = cell.extended_rmse_N;
    const PhaseInterval* interval = phases.find(*cell.phase);
    double sum = 0.0;
    for (std::size_t i = interval->begin; i < interval->end; ++i)
      sum += measured.force(cell.component)[i] - before.force(cell.component)[i];
    best.mean_residual_N = sum / static_cast<double>(interval->end - interval->begin);
  }
  return best;
}

// sqrt(mean over the cell of r^2 / var): the residual of a phase and component in units of
// one more pile's scatter plus the noise (chaos.variance holds both)
double chaos_scaled_rms(const Record& measured, const Record& prediction, const ChaosProfile& chaos,
                        const PhaseInterval& interval, Component c) {
  const std::vector<double>& var = chaos.variance[static_cast<std::size_t>(c)];
  if (var.size() != measured.size() || interval.end <= interval.begin) return 0.0;
  double sum = 0.0;
  for (std::size_t i = interval.begin; i < interval.end; ++i) {
    const double r = measured.force(c)[i] - prediction.force(c)[i];
    sum += r * r / std::max(var[i], 1e-12);
  }
  return std::sqrt(sum / static_cast<double>(interval.end - interval.begin));
}

// The phase and component cells whose chaos-scaled RMS under `before` stands out (above
// min_standout), with that RMS
struct StandingCell {
  const PhaseInterval* interval;
  Component component;
  double rms;
};
std::vector<StandingCell> standing_cells(const Record& measured, const Record& before, const ChaosProfile& chaos,
                                         const PhaseSegmentation& phases, double min_standout) {
  std::vector<StandingCell> cells;
  for (const PhaseInterval& interval : phases.intervals)
    for (Component c : measured.components()) {
      const double rms = chaos_scaled_rms(measured, before, chaos, interval, c);
      if (rms > min_standout) cells.push_back({&interval, c, rms});
    }
  return cells;
}

// the largest relative drop of their chaos-scaled RMS under `after`; 0 if none stands out
double best_cell_drop(const Record& measured, const Record& after, const ChaosProfile& chaos,
                      const std::vector<StandingCell>& cells) {
  double best = 0.0;
  for (const StandingCell& cell : cells)
    best = std::max(best, 1.0 - chaos_scaled_rms(measured, after, chaos, *cell.interval, cell.component) / cell.rms);
  return best;
}

// n_eff/n of the residuals a correct model leaves: the measurement's chaos less the
// replicate mean, plus white noise (the replicates' chaos profile), = 1 / the correlation
// inflation of a parameter that every sample informs alike. With weights, of the weighted
// residuals sqrt(w) r: the quiet, uncorrelated samples of the approach then count as what they
// are, independent. This n_eff scores whole models; each parameter's sigma has its own inflation.
double effective_fraction(const AlignedComparison& a, const ChaosProfile& chaos, const std::vector<std::size_t>& samples,
                          const SampleWeights& weights) {
  if (a.replicates.size() < 2) return 0.0;
  std::array<std::vector<double>, 3> every_sample;
  for (std::size_t ci = 0; ci < 3; ++ci)
    if (!chaos.variance[ci].empty()) every_sample[ci].assign(chaos.variance[ci].size(), 1.0);
  return 1.0 / correlation_inflation(chaos, weights, every_sample, samples);
}

// The shift s (s) that best maps the reference trajectory onto the record's,
// x_record(t) ~ x_reference(t - s), over the samples up to until_s (the approach
// and the start of the push: there the motion is prescribed, not force-driven).
std::optional<double> trajectory_shift_s(const Record& record, const Record& reference, double until_s,
                                         double max_shift_s) {
  std::vector<std::size_t> use;
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < record.size(); ++i)
    if (record.time_s[i] <= until_s && record.time_s[i] - max_shift_s >= reference.time_s.front()) {
      use.push_back(i);
      lo = std::min(lo, reference.x_m[i]), hi = std::max(hi, reference.x_m[i]);
    }
  if (use.size() < 20 || hi - lo < 1e-3) return std::nullopt;  // the bucket does not move: no clock in it
  auto sse = [&](double shift) {
    double sum = 0.0;
    for (std::size_t i : use) {
      const double t = record.time_s[i] - shift;
      const double dx = record.x_m[i] - interpolate_linear(reference.time_s, reference.x_m, t);
      const double dz = record.z_m[i] - interpolate_linear(reference.time_s, reference.z_m, t);
      sum += dx * dx + dz * dz;
    }
    return sum;
  };
  const double step = 0.001;
  double best = 0.0, best_sse = sse(0.0);
  for (double shift = -max_shift_s; shift <= max_shift_s + 1e-12; shift += step)
    if (const double v = sse(shift); v < best_sse) best = shift, best_sse = v;
  const double a = sse(best - step), c = sse(best + step), curvature = a - 2.0 * best_sse + c;
  if (curvature > 0.0) best += 0.5 * (a - c) / curvature * step;
  return best;
}

}  // namespace

Diagnosis diagnose(const DiagnosisInput& input, const DiagnosisOptions& options) {
  const AlignedComparison& a = *input.aligned;
  Diagnosis d;
  d.min_significance = options.min_significance;
  const auto delta_bic = [&](const ModelFit& current, const ModelFit& candidate) {
    return options.weighted ? wald_delta_bic(current, candidate) : rss_delta_bic(current, candidate);
  };
  const Record centre = a.band.centre_record();
  d.baseline_comparison = compare(a.measured, a.band, a.phases, a.noise_sigma_N, options.significance, a.measured_series);

  // spikes: more replaced samples than the filter touches in Gaussian noise, or in the
  // model's own records (their transients are no instrument's fault)
  const double noise_expected = 5e-4 * static_cast<double>(a.raw_samples);
  const double model_expected = a.replicate_spike_rate * static_cast<double>(a.raw_samples);
  const double expected_false = std::max(noise_expected, model_expected);
  const double spike_threshold = expected_false + 4.0 * std::sqrt(expected_false) + 1.0;
  std::optional<NamedEffect> spikes;
  std::optional<NamedEffect> time_lag;
  // or two or more of them larger than any of the model's random transients, at times where
  // no replicate has one (model_transients.h: about 4 % by chance with six replicates)
  const bool many = static_cast<double>(a.spikes_removed) > spike_threshold;
  const bool beyond_model = a.spikes_beyond_model >= options.min_spikes_beyond_model;
  if (many || beyond_model) {
    NamedEffect s;
    s.effect = "spikes";
    s.parameters.push_back({"spikes", static_cast<double>(a.spikes_removed), std::sqrt(expected_false), 0.0, "", false});
    s.decided_by = "the Hampel filter replaced " + std::to_string(a.spikes_removed) + " samples, where noise alone would "
                   "touch about " + fmt(noise_expected, 2) + " and the model's own transients about " +
                   fmt(model_expected, 2) + "; " + std::to_string(a.spikes_beyond_model) +
                   " of them larger than the replicates' largest random transient (" +
                   fmt(a.largest_model_transient_N, 3) + " N) where no replicate has one";
    spikes = s;
  }

  // time_lag: both records are zeroed at their force contact, so a lag between the
  // force and trajectory channels shows as a shifted trajectory. The replicates'
  // own shifts (different piles touch at different times) are its scatter. Records
  // aligned by their paths have no such shift: there the lag shifts the forces and is
  // fitted as a model term with the other instrumental candidates.
  if (!a.aligned_by_path && a.measured.has_trajectory() && a.replicates.size() >= 1 &&
      a.replicates.front().has_trajectory()) {
    const Record& reference = a.replicates.front();
    const std::optional<double> measured_shift = trajectory_shift_s(a.measured, reference, 1.0, options.max_lag_s);
    std::vector<double> shifts;
    for (const Record& r : a.replicates)
      if (const std::optional<double> s = trajectory_shift_s(r, reference, 1.0, options.max_lag_s)) shifts.push_back(*s);
    if (measured_shift && !shifts.empty()) {
      double mean = 0.0, var = 0.0;
      for (double s : shifts) mean += s / static_cast<double>(shifts.size());
      for (double s : shifts) var += (s - mean) * (s - mean);
      var = shifts.size() > 1 ? var / static_cast<double>(shifts.size() - 1) : 0.0;
      const double resolution = 0.1 * median_time_step_s(a.measured);  // the contact detector's ~1/10 sample
      const double sigma =
          std::sqrt(var * new_draws_variance_factor(shifts.size(), a.measured_records) + resolution * resolution);
      // forces delayed by L against the trajectory: after zeroing on the forces the
      // trajectory runs L early, x_meas(t) = x_sim(t + L), a shift of -L
      const ParameterEstimate lag{"time_lag", -(*measured_shift - mean), sigma, 0.0, "s", false};
      CandidateResult r;
      r.effect = "time_lag";
      r.status = "fitted from the trajectory (forces and trajectory zeroed at the force contact)";
      d.screening.push_back(r);
      if (lag.significance() > options.min_significance && std::abs(lag.value) > 2.0 * resolution) {
        NamedEffect n;
        n.effect = "time_lag";
        n.parameters.push_back(lag);
        n.decided_by = "the measured trajectory runs " + fmt(lag.value, 3) + " s against the forces, the replicates' "
                       "scatter is " + fmt(std::sqrt(var), 2) + " s";
        time_lag = n;
      }
      d.messages.push_back("time_lag from the trajectory: " + fmt(lag.value, 3) + " +- " + fmt(sigma, 2) + " s");
    }
  }
  if (time_lag) d.effects.push_back(*time_lag);

  ModelContext context{&a.measured, &centre, {}, options.max_lag_s, 41};
  const SampleWeights weights = options.weighted ? sample_weights(a) : SampleWeights{};
  context.weights = &weights;
  const ChaosProfile chaos = chaos_profile(a);
  if (options.weighted) context.chaos = &chaos;
  context.effective_fraction = effective_fraction(a, chaos, scored_samples(context), weights);
  d.baseline_fit = fit_effect_model(context, {});
  d.extended = centre;
  auto finish = [&](const Record& extended) {
    d.extended = extended;
    d.errors = error_cells(a.measured, centre, extended, a.phases);
    ScatterBand band = a.band;
    band.centre_N = extended.force_N;
    for (Component c : kAllComponents)
      if (!band.half_width_N[static_cast<std::size_t>(c)].empty() && extended.force(c).empty())
        band.centre_N[static_cast<std::size_t>(c)] = a.band.centre_N[static_cast<std::size_t>(c)];
    d.extended_comparison = compare(a.measured, band, a.phases, a.noise_sigma_N, options.significance, a.measured_series);
  };
  if (spikes) d.effects.push_back(*spikes);

  if (!d.baseline_comparison.any_significant) {
    d.verdict = spikes || time_lag ? "cause found" : "no significant discrepancy";
    d.messages.push_back("the measurement lies within the baseline's scatter and the noise: no candidate is fitted");
    finish(centre);
    return d;
  }

  // --- screening: every candidate alone -----------------------------------------------------
  std::vector<std::string> names = input.candidates;
  if (names.empty())
    for (const EffectInfo& e : effect_catalogue()) names.push_back(e.name);
  std::map<std::string, PhysicalResponse> responses;  // the mean over the probe piles
  PileResponses learnt;  // each pile's (response_scatter leaves an effect of one pile alone)
  const std::vector<std::vector<std::string>> piles =
      input.probe_piles.empty() ? std::vector<std::vector<std::string>>{{}} : input.probe_piles;
  std::vector<Record> references;  // the baseline re-simulated on each probe pile
  auto simulate = [&](const std::vector<std::string>& overrides) {
    ++d.runs_spent;
    return on_grid(align_simulation(a.measured, input.simulator(overrides), input.alignment).record, a.measured.time_s);
  };
  auto on_pile = [&](std::size_t pile, std::vector<std::string> overrides) {
    overrides.insert(overrides.begin(), piles[pile].begin(), piles[pile].end());
    return overrides;
  };
  auto simulate_references = [&] {
    for (std::size_t p = references.size(); p < piles.size(); ++p) references.push_back(simulate(on_pile(p, {})));
  };
  // what a probe run on pile p is compared with: that pile's own baseline run (common random
  // numbers), or the runs' mean for an effect whose probes make other grains
  auto reference_for = [&](const EffectInfo& effect, std::size_t p) -> const Record& {
    if (effect.other_grains) return centre;
    simulate_references();
    return references[p];
  };
  // a model's fit: sigmas at least the pile scatter, widened by the physical responses' own
  auto fit_terms = [&](const std::vector<std::string>& terms) {
    ModelFit fit = fit_with_pile_scatter(a, context, terms);
    add_response_scatter(fit, context, terms, learnt, a.measured_records);
    return fit;
  };
  // A physical parameter fitted (within `terms`) at the edge of its probes: probed one step
  // further out on every pile and the terms fitted again (physical_response.h:
  // next_probe_outward), at most options.max_probe_extensions times per candidate, in the
  // screening or, when another effect hid it there, in the forward selection
  std::map<std::string, std::size_t> extensions;
  auto extended_fit = [&](const std::string& name, const std::vector<std::string>& terms, ModelFit fit, int* runs) {
    const EffectInfo* info = find_effect(name);
    while (info && info->kind == EffectKind::physical && learnt.contains(name) &&
           extensions[name] < options.max_probe_extensions) {
      const ParameterEstimate* p = parameter(fit, name);
      if (!p || p->significance() < options.extension_significance) break;
      std::vector<PhysicalResponse>& per_pile = learnt[name];
      const std::optional<double> next = next_probe_outward(per_pile.front().values, p->value,
                                                            std::max(info->min, info->probe_floor), info->max);
      if (!next) break;
      ++extensions[name];
      const int runs_before = d.runs_spent;
      try {
        const double key_value = scene_key_value(*info, input.scene_values);
        for (std::size_t k = 0; k < piles.size(); ++k)
          per_pile[k].add(*next, force_difference(simulate(on_pile(k, {scene_override(*info, *next, key_value)})),
                                                  reference_for(*info, k)));
      } catch (const std::exception& e) {
        d.messages.push_back(name + ": the probe at " + fmt(*next, 4) + " failed (" + e.what() + "); kept the fit");
        break;
      }
      if (runs) *runs += d.runs_spent - runs_before;
      d.messages.push_back(name + " fitted at " + fmt(p->value, 4) + ", at the edge of its probes: probed at " +
                           fmt(*next, 4) + " too");
      responses[name] = mean_response(per_pile);
      fit = fit_terms(terms);
    }
    return fit;
  };
  for (const std::string& name : names) {
    const EffectInfo* info = find_effect(name);
    if (!info) throw std::invalid_argument(unknown_effect_message(name));
    // from preprocessing and (unless aligned by the path) the trajectory, above
    if (name == "spikes" || (name == "time_lag" && !a.aligned_by_path)) continue;
    CandidateResult result;
    result.effect = name;
    result.kind = info->kind;
    if (info->kind == EffectKind::physical) {
      if (!input.simulator) {
        result.status = "skipped: needs re-simulation (give --scene so that diagnose can run the scene)";
      } else if (options.skip_unimplemented && !info->implemented) {
        result.status = "skipped: bucketdem run does not read the scene key " + info->scene_key + " yet";
      } else {
        const int runs_before = d.runs_spent;
        try {
          std::vector<PhysicalResponse> per_pile;
          const double key_value = scene_key_value(*info, input.scene_values);
          for (std::size_t p = 0; p < piles.size(); ++p) {
            PhysicalResponse response;
            response.effect = name;
            response.baseline = model_value(*info, input.scene_values);
            const Record& reference = reference_for(*info, p);
            response.add(response.baseline, force_difference(reference, reference));
            for (double probe : probe_values_for(*info, response.baseline))
              response.add(probe, force_difference(simulate(on_pile(p, {scene_override(*info, probe, key_value)})),
                                                   reference));
            per_pile.push_back(std::move(response));
          }
          responses[name] = mean_response(per_pile);
          context.responses[name] = &responses[name];
          learnt[name] = std::move(per_pile);
        } catch (const std::exception& e) {
          result.status = std::string("skipped: the simulation failed: ") + e.what();
        }
        result.runs = d.runs_spent - runs_before;
      }
      if (!result.status.empty()) {
        d.messages.push_back(name + " " + result.status);
        d.screening.push_back(result);
        continue;
      }
    }
    result.term = name;
    result.fit = extended_fit(name, {name}, fit_terms({name}), &result.runs);
    result.delta_bic = delta_bic(*d.baseline_fit, *result.fit);
    if (name == "sensor_offset")
      for (Component c : a.measured.components()) {
        if (!centre.has(c)) continue;
        const std::string one = name + "." + std::string(component_column(c));
        ModelFit fit = fit_terms({one});
        const double gain = delta_bic(*d.baseline_fit, fit);
        if (gain > result.delta_bic) result.term = one, result.fit = std::move(fit), result.delta_bic = gain;
      }
    result.status = "fitted";
    d.screening.push_back(std::move(result));
  }

  // --- forward selection ----------------------------------------------------------------------
  std::vector<std::string> selected, selected_terms;  // catalogue names, and the model terms fitted
  ModelFit current = *d.baseline_fit;
  const std::optional<double> gamma_measured = input.metadata.bulk_unit_weight_kN_m3;
  const std::optional<double> gamma_simulated = input.simulated_bulk_unit_weight_kN_m3;
  // side evidence: is the candidate consistent with the measured bulk unit weight?
  auto unit_weight_check = [&](const std::string& effect, const ModelFit& fit, std::string* why) -> std::optional<bool> {
    if (!gamma_measured || !gamma_simulated) return std::nullopt;
    double predicted = *gamma_simulated;
    if (effect == "density")
      if (const ParameterEstimate* p = parameter(fit, "density")) predicted *= p->value / p->baseline;
    // the lab's uncertainty and the simulated piles' own scatter (scaled with the prediction)
    const double lab = options.unit_weight_relative_sigma * *gamma_measured;
    const double piles = input.simulated_bulk_unit_weight_scatter_kN_m3 * predicted / *gamma_simulated;
    const double sigma = std::sqrt(lab * lab + piles * piles);
    const double z = std::abs(predicted - *gamma_measured) / sigma;
    if (why)
      *why = effect + " predicts a bulk unit weight of " + fmt(predicted, 4) + " kN/m^3, measured " +
             fmt(*gamma_measured, 4) + " kN/m^3 (" + fmt(z, 2) + " sigma of " + fmt(sigma, 2) + " kN/m^3: " +
             fmt(100.0 * options.unit_weight_relative_sigma, 2) + " % of the lab's and the piles' own scatter, " +
             fmt(input.simulated_bulk_unit_weight_scatter_kN_m3, 2) + " kN/m^3)";
    return z <= 2.0;
  };
  std::vector<Record> steps{centre};
  for (std::size_t step = 0; step < options.max_effects; ++step) {
    struct Trial {
      std::string effect;
      std::string term;  // the model term (CandidateResult::term)
      ModelFit fit;
      double delta_bic;
    };
    std::vector<Trial> acceptable;
    const std::vector<StandingCell> standing =
        options.weighted
            ? standing_cells(a.measured, current.prediction, chaos, a.phases, options.min_cell_standout)
            : std::vector<StandingCell>{};
    for (const CandidateResult& c : d.screening) {
      if (!c.fit || std::find(selected.begin(), selected.end(), c.effect) != selected.end()) continue;
      const std::string term = c.term.empty() ? c.effect : c.term;
      std::vector<std::string> model = selected_terms;
      model.push_back(term);
      ModelFit fit = step == 0 ? *c.fit : extended_fit(c.effect, model, fit_terms(model), nullptr);
      const double delta = delta_bic(current, fit);
      const double significance = new_parameter_significance(fit, c.effect);
      const double rms_drop = current.score_rms() > 0.0 ? 1.0 - fit.score_rms() / current.score_rms() : 0.0;
      const double cell_drop = best_cell_drop(a.measured, fit.prediction, chaos, standing);
      const bool strong = delta > options.selection_delta_bic;
      const bool big = rms_drop > options.min_rms_reduction || cell_drop > options.min_rms_reduction;
      if (strong && significance > options.min_significance && big) {
        acceptable.push_back({c.effect, term, std::move(fit), delta});
      } else if (significance > options.min_significance) {
        // say why a clearly non-zero parameter is not named (the report would only show its fit)
        d.messages.push_back(c.effect + " is " + fmt(significance, 2) + " sigma from the model's value but not named: " +
                             (strong ? "" : "BIC gain " + fmt(delta, 3) + " (more than " +
                                                fmt(options.selection_delta_bic) + " asked)") +
                             (!strong && !big ? ", " : "") +
                             (big ? "" : "it lowers the fitted RMS by " + fmt(100.0 * rms_drop, 2) + " % (" +
                                             fmt(100.0 * options.min_rms_reduction) + " % asked), and that of no " +
                                             "phase standing out by more"));
      }
    }
    // A candidate that contradicts a side measurement is out: density on its own claim
    // (it changes the unit weight it predicts), the others only where a rival agrees with
    // the measurement. Where none does and none claims a unit weight of its own, the
    // measurement says that the truth's pile differs from the simulated ones, which no
    // candidate here explains, not which of them is wrong. (Holding every candidate to it
    // would let a truth pile 2.5 sigma loose reject a 300-BIC offset.)
    std::vector<std::optional<bool>> agrees(acceptable.size());
    std::vector<std::string> why(acceptable.size());
    bool any_agrees = false;
    for (std::size_t k = 0; k < acceptable.size(); ++k) {
      agrees[k] = unit_weight_check(acceptable[k].effect, acceptable[k].fit, &why[k]);
      any_agrees = any_agrees || (agrees[k] && *agrees[k]);
    }
    std::vector<Trial> consistent;
    std::string unexplained;  // the first disagreement kept
    for (std::size_t k = 0; k < acceptable.size(); ++k) {
      if (agrees[k] && !*agrees[k]) {
        if (acceptable[k].effect == "density" || any_agrees) {
          d.messages.push_back("rejected " + acceptable[k].effect + ": " + why[k]);
          continue;
        }
        if (unexplained.empty()) unexplained = why[k];
      }
      consistent.push_back(std::move(acceptable[k]));
    }
    if (!unexplained.empty())
      d.messages.push_back("the measured bulk unit weight agrees with no candidate (" + unexplained +
                           "): the measured pile differs from the simulated ones; not used to choose");
    if (consistent.empty()) break;
    std::sort(consistent.begin(), consistent.end(), [](const Trial& x, const Trial& y) { return x.delta_bic > y.delta_bic; });
    std::vector<const Trial*> ties;
    for (const Trial& t : consistent)
      if (t.delta_bic >= consistent.front().delta_bic - options.ambiguity_delta_bic ||
          t.fit.score_rms() <= (1.0 + options.ambiguity_rms_fraction) * consistent.front().fit.score_rms())
        ties.push_back(&t);
    const bool decided_by_unit_weight = consistent.size() < acceptable.size();
    // A tie is tested by fitting the tied candidates together (an encompassing test): when
    // one keeps its significance there and every rival falls below min_significance, the
    // rivals were proxies of it (a lag mimics a gain on a rising force) and it is chosen.
    // Two that scale the forces alike (a gain and a denser soil) share the evidence in the
    // joint fit, neither stays significant, and the tie stands.
    std::optional<std::string> tie_decided;
    if (ties.size() > 1 && options.resolve_ties_jointly) {
      std::vector<std::string> joint = selected_terms;
      for (const Trial* t : ties) joint.push_back(t->term);
      const ModelFit together = fit_terms(joint);
      std::vector<std::size_t> survivors;
      std::ostringstream joint_text;
      for (std::size_t k = 0; k < ties.size(); ++k) {
        const double z = new_parameter_significance(together, ties[k]->effect);
        joint_text << (k ? ", " : "") << ties[k]->effect << " " << fmt(z, 2) << " sigma";
        if (z > options.min_significance) survivors.push_back(k);
      }
      d.messages.push_back("the tied candidates fitted together: " + joint_text.str());
      if (survivors.size() == 1) {
        const Trial* chosen = ties[survivors.front()];
        ties = {chosen};
        tie_decided = "a joint fit with its rivals, where only it stays beyond " + fmt(options.min_significance) +
                      " sigma (" + joint_text.str() + ")";
      }
    }
    if (ties.size() > 1) {
      Ambiguity amb;
      std::ostringstream msg;
      for (const Trial* t : ties) {
        amb.effects.push_back(t->effect);
        amb.separating_measurements.push_back(separating_measurement(t->effect));
        NamedEffect n;
        n.effect = t->effect;
        n.kind = find_effect(t->effect)->kind;
        n.parameters = t->fit.parameters;
        n.delta_bic = t->delta_bic;
        n.evidence = evidence_of(a.measured, current.prediction, t->fit.prediction, a.phases);
        n.decided_by = "ambiguous";
        d.effects.push_back(n);
      }
      msg << "these candidates explain the data equally well (BIC within " << fmt(options.ambiguity_delta_bic)
          << " or RMS within " << fmt(100.0 * options.ambiguity_rms_fraction) << " %):";
      for (std::size_t k = 0; k < amb.effects.size(); ++k)
        msg << (k ? ";" : "") << " " << amb.effects[k] << " (measure " << amb.separating_measurements[k] << ")";
      msg << ". The diagnosis does not pick one.";
      amb.message = msg.str();
      d.ambiguity = amb;
      break;
    }
    const Trial& best = *ties.front();
    NamedEffect n;
    n.effect = best.effect;
    n.kind = find_effect(best.effect)->kind;
    for (const ParameterEstimate& p : best.fit.parameters)
      if (p.name == best.effect || p.name.rfind(best.effect + ".", 0) == 0) n.parameters.push_back(p);
    n.delta_bic = best.delta_bic;
    n.evidence = evidence_of(a.measured, current.prediction, best.fit.prediction, a.phases);
    if (decided_by_unit_weight) {
      std::string why;
      unit_weight_check(best.effect, best.fit, &why);
      n.decided_by = "the measured bulk unit weight (" + why + ")";
    }
    if (tie_decided) n.decided_by += (n.decided_by.empty() ? "" : "; ") + *tie_decided;
    d.effects.push_back(n);
    selected.push_back(best.effect);
    selected_terms.push_back(best.term);
    current = best.fit;
  }
  d.selected_fit = current;
  // later joins refit earlier parameters: report the final model's values
  for (NamedEffect& n : d.effects) {
    if (n.effect == "spikes" || (n.effect == "time_lag" && !a.aligned_by_path) || n.decided_by == "ambiguous") continue;
    n.parameters.clear();
    for (const ParameterEstimate& p : current.parameters)
      if (p.name == n.effect || p.name.rfind(n.effect + ".", 0) == 0) n.parameters.push_back(p);
  }

  // --- extension and confirmation -------------------------------------------------------------
  Record extended = current.prediction;
  std::vector<std::string> physical;
  for (const std::string& s : selected)
    if (find_effect(s)->kind == EffectKind::physical) physical.push_back(s);
  if (!physical.empty()) {
    for (const std::string& s : physical) {
      const EffectInfo& e = *find_effect(s);
      d.extended_overrides.push_back(scene_override(e, parameter(current, s)->value, scene_key_value(e, input.scene_values)));
    }
    if (options.confirm && input.simulator) {
      // on every probe pile, the mean difference from its reference added to the centre; the
      // runs' mean is the reference of every pile when one of the effects makes other grains
      const EffectInfo* unpaired = nullptr;
      for (const std::string& s : physical)
        if (find_effect(s)->other_grains) unpaired = find_effect(s);
      Record reference_run = centre;
      const double share = 1.0 / static_cast<double>(piles.size());
      for (std::size_t p = 0; p < piles.size(); ++p) {
        const Record delta = force_difference(simulate(on_pile(p, d.extended_overrides)),
                                              reference_for(unpaired ? *unpaired : *find_effect(physical.front()), p));
        for (Component c : centre.components())
          if (delta.has(c))
            for (std::size_t i = 0; i < centre.size(); ++i) reference_run.force(c)[i] += share * delta.force(c)[i];
      }
      // the selected instrumental terms, refitted on the confirmed forces
      std::vector<std::string> instrumental;
      for (std::size_t k = 0; k < selected.size(); ++k)
        if (find_effect(selected[k])->kind == EffectKind::instrumental) instrumental.push_back(selected_terms[k]);
      ModelContext confirmed{&a.measured, &reference_run, {}, options.max_lag_s, 41};
      confirmed.weights = &weights;
      confirmed.chaos = context.chaos;
      const ModelFit refit = fit_effect_model(confirmed, instrumental);
      extended = refit.prediction;
      std::ostringstream note;
      note << "confirmed by a full run at " << d.extended_overrides.front()
           << (d.extended_overrides.size() > 1 ? " (and the others)" : "") << ": RMS " << fmt(refit.rms_N())
           << " N, the interpolated model predicted " << fmt(current.rms_N()) << " N";
      d.messages.push_back(note.str());
    }
  }
  finish(extended);
  const bool named = std::any_of(d.effects.begin(), d.effects.end(),
                                 [](const NamedEffect& n) { return n.effect != "spikes"; });
  if (named || spikes || time_lag)
    d.verdict = "cause found";
  else
    d.verdict = "unexplained residual";
  const std::size_t unexamined = static_cast<std::size_t>(std::count_if(
      d.screening.begin(), d.screening.end(),
      [](const CandidateResult& r) { return r.kind == EffectKind::physical && !r.fit; }));
  if (unexamined > 0 && (named || d.verdict == "unexplained residual"))
    d.messages.insert(d.messages.begin(), std::to_string(unexamined) + " physical candidate(s) were not examined (see "
                                          "below): the named cause is only the best of those that were");
  if (named && d.extended_comparison && d.extended_comparison->any_significant)
    d.messages.push_back("after the extension some phase/component differences still stand out of the scatter");
  return d;
}

}  // namespace analysis
