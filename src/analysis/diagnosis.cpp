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
  const std::optional<Effect> id = effect_from_name(effect);
  if (!id) return "";
  switch (*id) {
    case Effect::particle_size: return "a sieve analysis of the gravel (its D50)";
    case Effect::interface_friction: return "a sliding test of the gravel on the bucket's steel (friction angle)";
    case Effect::rolling_resistance: return "the pile's angle of repose (metadata slope_angle_deg)";
    case Effect::density: return "the pile's bulk unit weight (metadata bulk_unit_weight_kN_m3)";
    case Effect::bucket_geometry: return "the bucket's drawings";
    case Effect::bin_width: return "the bin's width between the side plates";
    case Effect::sensor_offset: return "the load cells' reading with the bucket in the air (their zero)";
    case Effect::sensor_gain: return "a calibration of the load cells with a known weight";
    case Effect::time_lag: return "a synchronisation mark recorded by both the force and the trajectory channels";
    case Effect::spikes: return "the raw record";
  }
  return "";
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

// the fit's lag at its bound (effect_model_fit.h)
bool lag_at_its_bound(const ModelFit& fit, double max_lag_s) {
  for (const ParameterEstimate& p : fit.parameters)
    if (lag_at_its_bound(p, max_lag_s)) return true;
  return false;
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

// Spikes: more replaced samples than the Hampel filter touches in Gaussian noise, or in the
// model's own records (their transients are no instrument's fault), or two or more of them larger
// than any of the model's random transients, at times where no replicate has one
// (model_transients.h: about 4 % by chance with six replicates)
std::optional<NamedEffect> spikes_effect(const AlignedComparison& a, const DiagnosisOptions& options) {
  const double noise_expected = 5e-4 * static_cast<double>(a.raw_samples);
  const double model_expected = a.replicate_spike_rate * static_cast<double>(a.raw_samples);
  const double expected_false = std::max(noise_expected, model_expected);
  const double spike_threshold = expected_false + 4.0 * std::sqrt(expected_false) + 1.0;
  const bool many = static_cast<double>(a.spikes_removed) > spike_threshold;
  const bool beyond_model = a.spikes_beyond_model >= options.min_spikes_beyond_model;
  if (!many && !beyond_model) return std::nullopt;
  NamedEffect s;
  s.effect = effect_name(Effect::spikes);
  s.parameters.push_back({s.effect, static_cast<double>(a.spikes_removed), std::sqrt(expected_false), 0.0, "", false});
  s.decided_by = "the Hampel filter replaced " + std::to_string(a.spikes_removed) + " samples, where noise alone would "
                 "touch about " + fmt(noise_expected, 2) + " and the model's own transients about " +
                 fmt(model_expected, 2) + "; " + std::to_string(a.spikes_beyond_model) +
                 " of them larger than the replicates' largest random transient (" +
                 fmt(a.largest_model_transient_N, 3) + " N) where no replicate has one";
  return s;
}

// Time lag: both records are zeroed at their force contact, so a lag between the force and
// trajectory channels shows as a shifted trajectory. The replicates' own shifts (different piles
// touch at different times) are its scatter. Records aligned by their paths have no such shift:
// there the lag shifts the forces and is fitted as a model term with the other instrumental
// candidates. Adds its screening row and message to `d`.
std::optional<NamedEffect> time_lag_effect(const AlignedComparison& a, const DiagnosisOptions& options, Diagnosis& d) {
  if (a.aligned_by_path || !a.measured.has_trajectory() || a.replicates.empty() ||
      !a.replicates.front().has_trajectory())
    return std::nullopt;
  const Record& reference = a.replicates.front();
  const std::optional<double> measured_shift = trajectory_shift_s(a.measured, reference, 1.0, options.max_lag_s);
  std::vector<double> shifts;
  for (const Record& r : a.replicates)
    if (const std::optional<double> s = trajectory_shift_s(r, reference, 1.0, options.max_lag_s)) shifts.push_back(*s);
  if (!measured_shift || shifts.empty()) return std::nullopt;
  double mean = 0.0, var = 0.0;
  for (double s : shifts) mean += s / static_cast<double>(shifts.size());
  for (double s : shifts) var += (s - mean) * (s - mean);
  var = shifts.size() > 1 ? var / static_cast<double>(shifts.size() - 1) : 0.0;
  const double resolution = 0.1 * median_time_step_s(a.measured);  // the contact detector's ~1/10 sample
  const double sigma =
      std::sqrt(var * new_draws_variance_factor(shifts.size(), a.measured_records) + resolution * resolution);
  // forces delayed by L against the trajectory: after zeroing on the forces the
  // trajectory runs L early, x_meas(t) = x_sim(t + L), a shift of -L
  const ParameterEstimate lag{std::string(effect_name(Effect::time_lag)), -(*measured_shift - mean), sigma, 0.0, "s", false};
  CandidateResult r;
  r.effect = effect_name(Effect::time_lag);
  r.status = "fitted from the trajectory (forces and trajectory zeroed at the force contact)";
  d.screening.push_back(r);
  std::optional<NamedEffect> found;
  if (lag.significance() > options.min_significance && std::abs(lag.value) > 2.0 * resolution) {
    NamedEffect n;
    n.effect = effect_name(Effect::time_lag);
    n.parameters.push_back(lag);
    n.decided_by = "the measured trajectory runs " + fmt(lag.value, 3) + " s against the forces, the replicates' "
                   "scatter is " + fmt(std::sqrt(var), 2) + " s";
    found = n;
  }
  d.messages.push_back("time_lag from the trajectory: " + fmt(lag.value, 3) + " +- " + fmt(sigma, 2) + " s");
  d.detection_limits.push_back({"time_lag", "time_lag", "s", 0.0,
                                std::max(options.min_significance * sigma, 2.0 * resolution)});
  return found;
}

// the parameters of `fit` that `effect` brought into the model
std::vector<ParameterEstimate> effect_parameters(const ModelFit& fit, const std::string& effect) {
  std::vector<ParameterEstimate> out;
  for (const ParameterEstimate& p : fit.parameters)
    if (p.name == effect || p.name.rfind(effect + ".", 0) == 0) out.push_back(p);
  return out;
}

// a candidate that passed the forward selection's thresholds in one step
struct Trial {
  std::string effect;
  std::string term;  // the model term (CandidateResult::term)
  ModelFit fit;
  double delta_bic;
};

// The stages of the diagnosis on what they share: the aligned records, the weights and chaos
// the fits use, the probe piles with their runs and learnt responses, the model the forward
// selection has grown, and the Diagnosis being filled in. Built in place (the model context
// points into it).
class DiagnosisStages {
 public:
  DiagnosisStages(const DiagnosisInput& input, const DiagnosisOptions& options);
  DiagnosisStages(const DiagnosisStages&) = delete;
  DiagnosisStages& operator=(const DiagnosisStages&) = delete;

  Diagnosis run();

 private:
  double delta_bic(const ModelFit& current, const ModelFit& candidate) const {
    return options_.weighted ? wald_delta_bic(current, candidate) : rss_delta_bic(current, candidate);
  }
  // a re-simulation with `overrides`, aligned like the baseline's and on the measured grid
  Record simulate(const std::vector<std::string>& overrides);
  // has the runs of these requests made at once (input.prepare_runs), before they are simulated
  void prepare(const std::vector<std::vector<std::string>>& requests) const;
  std::vector<std::vector<std::string>> screening_runs(const std::vector<std::string>& names) const;
  std::vector<std::string> on_pile(std::size_t pile, std::vector<std::string> overrides) const;
  const Record& reference_for(const EffectInfo& effect, std::size_t pile);
  ModelFit fit_terms(const std::vector<std::string>& terms);
  ModelFit extended_fit(const std::string& name, const std::vector<std::string>& terms, ModelFit fit, int* runs);
  void probe_response(const EffectInfo& info, CandidateResult& result);
  void screen_candidate(const std::string& name);
  std::optional<bool> unit_weight_check(const std::string& effect, const ModelFit& fit, std::string* why) const;
  std::vector<Trial> acceptable_trials(std::size_t step);
  std::vector<Trial> consistent_with_unit_weight(std::vector<Trial> acceptable);
  std::optional<std::string> resolve_tie_jointly(std::vector<const Trial*>& ties);
  void report_ambiguity(const std::vector<const Trial*>& ties);
  void name_effect(const Trial& best, bool decided_by_unit_weight, const std::optional<std::string>& tie_decided);
  bool selection_step(std::size_t step);
  void forward_selection();
  std::vector<std::string> physical_overrides(const ModelFit& fit) const;
  Record run_on_new_pile(std::size_t pile, const std::vector<std::string>& overrides);
  std::vector<PilePredictions> new_pile_predictions(const ModelFit& without, const ModelFit& with);
  std::vector<PilePredictions> left_out_predictions(const std::vector<std::string>& without_terms,
                                                    const std::vector<std::string>& with_terms) const;
  void confirm_selection();
  void collect_detection_limits(const std::vector<std::string>& names);
  void collect_profiles();
  void demote_unconfirmed(const std::vector<std::string>& kept, const std::vector<std::string>& kept_terms);
  Record extend_and_confirm();
  void finish(const Record& extended);
  void conclude(bool spikes_or_lag);

  const DiagnosisInput& input_;
  const DiagnosisOptions& options_;
  const AlignedComparison& a_;
  const Record centre_;
  const SampleWeights weights_;
  const ChaosProfile chaos_;
  ModelContext context_;
  const std::vector<std::vector<std::string>> piles_;
  std::vector<Record> references_;  // the baseline re-simulated on each probe pile
  std::map<std::vector<std::string>, Record> new_pile_runs_;  // the confirmation's, by request
  std::map<std::string, PhysicalResponse> responses_;  // the mean over the probe piles
  PileResponses learnt_;  // each pile's (response_scatter leaves an effect of one pile alone)
  std::map<std::string, std::size_t> extensions_;  // probes added outward, per candidate
  std::vector<std::string> selected_, selected_terms_;  // catalogue names, and the model terms fitted
  ModelFit current_;  // the model the forward selection has reached
  Diagnosis d_;
};

DiagnosisStages::DiagnosisStages(const DiagnosisInput& input, const DiagnosisOptions& options)
    : input_(input),
      options_(options),
      a_(*input.aligned),
      centre_(a_.band.centre_record()),
      weights_(options.weighted ? sample_weights(a_) : SampleWeights{}),
      chaos_(chaos_profile(a_)),
      context_{&a_.measured, &centre_, {}, options.max_lag_s, 41},
      piles_(input.probe_piles.empty() ? std::vector<std::vector<std::string>>{{}} : input.probe_piles) {
  d_.min_significance = options.min_significance;
  context_.weights = &weights_;
  if (options.weighted) context_.chaos = &chaos_;
}

Record DiagnosisStages::simulate(const std::vector<std::string>& overrides) {
  ++d_.runs_spent;
  return on_grid(align_simulation(a_.measured, input_.simulator(overrides), input_.alignment).record, a_.measured.time_s);
}

void DiagnosisStages::prepare(const std::vector<std::vector<std::string>>& requests) const {
  if (input_.simulator && input_.prepare_runs && !requests.empty()) input_.prepare_runs(requests);
}

// every run the screening of `names` spends on probes and references (probe_response)
std::vector<std::vector<std::string>> DiagnosisStages::screening_runs(const std::vector<std::string>& names) const {
  std::vector<std::vector<std::string>> out;
  bool references = false;
  for (const std::string& name : names) {
    const EffectInfo* info = find_effect(name);
    if (!info || info->kind != EffectKind::physical || (options_.skip_unimplemented && !info->implemented)) continue;
    try {
      const double key_value = scene_key_value(*info, input_.scene_values);
      const double baseline = model_value(*info, input_.scene_values);
      for (std::size_t p = 0; p < piles_.size(); ++p)
        for (double probe : probe_values_for(*info, baseline))
          out.push_back(on_pile(p, {scene_override(*info, probe, key_value)}));
      references = references || !info->other_grains;
    } catch (const std::exception&) {  // the screening reports it
    }
  }
  if (references)
    for (std::size_t p = 0; p < piles_.size(); ++p) out.push_back(on_pile(p, {}));
  return out;
}

std::vector<std::string> DiagnosisStages::on_pile(std::size_t pile, std::vector<std::string> overrides) const {
  overrides.insert(overrides.begin(), piles_[pile].begin(), piles_[pile].end());
  return overrides;
}

// what a probe run on pile p is compared with: that pile's own baseline run (common random
// numbers), or the runs' mean for an effect whose probes make other grains
const Record& DiagnosisStages::reference_for(const EffectInfo& effect, std::size_t pile) {
  if (effect.other_grains) return centre_;
  for (std::size_t p = references_.size(); p < piles_.size(); ++p) references_.push_back(simulate(on_pile(p, {})));
  return references_[pile];
}

// a model's fit: sigmas at least the pile scatter, widened by the physical responses' own
ModelFit DiagnosisStages::fit_terms(const std::vector<std::string>& terms) {
  ModelFit fit = fit_with_pile_scatter(a_, context_, terms, piles_.size());
  add_response_scatter(fit, context_, terms, learnt_, a_.measured_records);
  return fit;
}

// A physical parameter fitted (within `terms`) at the edge of its probes: probed one step
// further out on every pile and the terms fitted again (physical_response.h:
// next_probe_outward), at most options.max_probe_extensions times per candidate, in the
// screening or, when another effect hid it there, in the forward selection
ModelFit DiagnosisStages::extended_fit(const std::string& name, const std::vector<std::string>& terms, ModelFit fit,
                                       int* runs) {
  const EffectInfo* info = find_effect(name);
  while (info && info->kind == EffectKind::physical && learnt_.contains(name) &&
         extensions_[name] < options_.max_probe_extensions) {
    const ParameterEstimate* p = parameter(fit, name);
    if (!p || p->significance() < options_.extension_significance) break;
    std::vector<PhysicalResponse>& per_pile = learnt_[name];
    const std::optional<double> next = next_probe_outward(per_pile.front().values, p->value,
                                                          std::max(info->min, info->probe_floor), info->max);
    if (!next) break;
    ++extensions_[name];
    const int runs_before = d_.runs_spent;
    try {
      const double key_value = scene_key_value(*info, input_.scene_values);
      std::vector<std::vector<std::string>> batch;
      for (std::size_t k = 0; k < piles_.size(); ++k) batch.push_back(on_pile(k, {scene_override(*info, *next, key_value)}));
      prepare(batch);
      for (std::size_t k = 0; k < piles_.size(); ++k)
        per_pile[k].add(*next, force_difference(simulate(on_pile(k, {scene_override(*info, *next, key_value)})),
                                                reference_for(*info, k)));
    } catch (const std::exception& e) {
      d_.messages.push_back(name + ": the probe at " + fmt(*next, 4) + " failed (" + e.what() + "); kept the fit");
      break;
    }
    if (runs) *runs += d_.runs_spent - runs_before;
    d_.messages.push_back(name + " fitted at " + fmt(p->value, 4) + ", at the edge of its probes: probed at " +
                          fmt(*next, 4) + " too");
    responses_[name] = mean_response(per_pile);
    fit = fit_terms(terms);
  }
  return fit;
}

// A physical candidate's response, probed on every pile around the scene's value; on failure
// the result's status says why
void DiagnosisStages::probe_response(const EffectInfo& info, CandidateResult& result) {
  const int runs_before = d_.runs_spent;
  try {
    std::vector<PhysicalResponse> per_pile;
    const double key_value = scene_key_value(info, input_.scene_values);
    for (std::size_t p = 0; p < piles_.size(); ++p) {
      PhysicalResponse response;
      response.effect = info.name;
      response.baseline = model_value(info, input_.scene_values);
      const Record& reference = reference_for(info, p);
      response.add(response.baseline, force_difference(reference, reference));
      for (double probe : probe_values_for(info, response.baseline))
        response.add(probe, force_difference(simulate(on_pile(p, {scene_override(info, probe, key_value)})),
                                             reference));
      per_pile.push_back(std::move(response));
    }
    responses_[info.name] = mean_response(per_pile);
    context_.responses[info.name] = &responses_[info.name];
    learnt_[info.name] = std::move(per_pile);
  } catch (const std::exception& e) {
    result.status = std::string("skipped: the simulation failed: ") + e.what();
  }
  result.runs = d_.runs_spent - runs_before;
}

// Screening: the candidate alone against the baseline
void DiagnosisStages::screen_candidate(const std::string& name) {
  const EffectInfo* info = find_effect(name);
  if (!info) throw std::invalid_argument(unknown_effect_message(name));
  // from preprocessing and (unless aligned by the path) the trajectory
  if (info->id == Effect::spikes || (info->id == Effect::time_lag && !a_.aligned_by_path)) return;
  CandidateResult result;
  result.effect = name;
  result.kind = info->kind;
  if (info->kind == EffectKind::physical) {
    if (!input_.simulator)
      result.status = "skipped: needs re-simulation (give --scene so that diagnose can run the scene)";
    else if (options_.skip_unimplemented && !info->implemented)
      result.status = "skipped: bucketdem run does not read the scene key " + info->scene_key + " yet";
    else
      probe_response(*info, result);
    if (!result.status.empty()) {
      d_.messages.push_back(name + " " + result.status);
      d_.screening.push_back(result);
      return;
    }
  }
  result.term = name;
  result.fit = extended_fit(name, {name}, fit_terms({name}), &result.runs);
  result.delta_bic = delta_bic(*d_.baseline_fit, *result.fit);
  if (info->id == Effect::sensor_offset)
    for (Component c : a_.measured.components()) {
      if (!centre_.has(c)) continue;
      const std::string one = name + "." + std::string(component_column(c));
      ModelFit fit = fit_terms({one});
      const double gain = delta_bic(*d_.baseline_fit, fit);
      if (gain > result.delta_bic) result.term = one, result.fit = std::move(fit), result.delta_bic = gain;
    }
  result.status = "fitted";
  d_.screening.push_back(std::move(result));
}

// side evidence: is the candidate consistent with the measured bulk unit weight?
std::optional<bool> DiagnosisStages::unit_weight_check(const std::string& effect, const ModelFit& fit,
                                                       std::string* why) const {
  const std::optional<double> gamma_measured = input_.metadata.bulk_unit_weight_kN_m3;
  const std::optional<double> gamma_simulated = input_.simulated_bulk_unit_weight_kN_m3;
  if (!gamma_measured || !gamma_simulated) return std::nullopt;
  double predicted = *gamma_simulated;
  if (is_effect(effect, Effect::density))
    if (const ParameterEstimate* p = parameter(fit, effect)) predicted *= p->value / p->baseline;
  // the lab's uncertainty and the simulated piles' own scatter (scaled with the prediction)
  const double lab = options_.unit_weight_relative_sigma * *gamma_measured;
  const double piles = input_.simulated_bulk_unit_weight_scatter_kN_m3 * predicted / *gamma_simulated;
  const double sigma = std::sqrt(lab * lab + piles * piles);
  const double z = std::abs(predicted - *gamma_measured) / sigma;
  if (why)
    *why = effect + " predicts a bulk unit weight of " + fmt(predicted, 4) + " kN/m^3, measured " +
           fmt(*gamma_measured, 4) + " kN/m^3 (" + fmt(z, 2) + " sigma of " + fmt(sigma, 2) + " kN/m^3: " +
           fmt(100.0 * options_.unit_weight_relative_sigma, 2) + " % of the lab's and the piles' own scatter, " +
           fmt(input_.simulated_bulk_unit_weight_scatter_kN_m3, 2) + " kN/m^3)";
  return z <= 2.0;
}

// The screened candidates not yet selected that, added to the current model, gain enough BIC,
// are significant and lower the RMS (overall or of a phase standing out) enough
std::vector<Trial> DiagnosisStages::acceptable_trials(std::size_t step) {
  std::vector<Trial> acceptable;
  const std::vector<StandingCell> standing =
      options_.weighted ? standing_cells(a_.measured, current_.prediction, chaos_, a_.phases, options_.min_cell_standout)
                        : std::vector<StandingCell>{};
  for (const CandidateResult& c : d_.screening) {
    if (!c.fit || std::find(selected_.begin(), selected_.end(), c.effect) != selected_.end()) continue;
    const std::string term = c.term.empty() ? c.effect : c.term;
    std::vector<std::string> model = selected_terms_;
    model.push_back(term);
    ModelFit fit = step == 0 ? *c.fit : extended_fit(c.effect, model, fit_terms(model), nullptr);
    const double delta = delta_bic(current_, fit);
    const double significance = new_parameter_significance(fit, c.effect);
    if (c.effect == "time_lag" && lag_at_its_bound(fit, options_.max_lag_s)) {
      d_.messages.push_back("time_lag is fitted at the edge of its range (" + fmt(options_.max_lag_s) +
                            " s): a term that runs to its bound stands in for something it does not model; not named");
      continue;
    }
    const double rms_drop = current_.score_rms() > 0.0 ? 1.0 - fit.score_rms() / current_.score_rms() : 0.0;
    const double cell_drop = best_cell_drop(a_.measured, fit.prediction, chaos_, standing);
    const bool strong = delta > options_.selection_delta_bic;
    const bool big = rms_drop > options_.min_rms_reduction || cell_drop > options_.min_rms_reduction;
    if (strong && significance > options_.min_significance && big) {
      acceptable.push_back({c.effect, term, std::move(fit), delta});
    } else if (significance > options_.min_significance) {
      // say why a clearly non-zero parameter is not named (the report would only show its fit)
      d_.messages.push_back(c.effect + " is " + fmt(significance, 2) + " sigma from the model's value but not named: " +
                            (strong ? "" : "BIC gain " + fmt(delta, 3) + " (more than " +
                                               fmt(options_.selection_delta_bic) + " asked)") +
                            (!strong && !big ? ", " : "") +
                            (big ? "" : "it lowers the fitted RMS by " + fmt(100.0 * rms_drop, 2) + " % (" +
                                            fmt(100.0 * options_.min_rms_reduction) + " % asked), and that of no " +
                                            "phase standing out by more"));
    }
  }
  return acceptable;
}

// A candidate that contradicts a side measurement is out: density on its own claim (it changes
// the unit weight it predicts), the others only where a rival agrees with the measurement. Where
// none does and none claims a unit weight of its own, the measurement says that the truth's pile
// differs from the simulated ones, which no candidate here explains, not which of them is wrong.
// (Holding every candidate to it would let a truth pile 2.5 sigma loose reject a 300-BIC offset.)
std::vector<Trial> DiagnosisStages::consistent_with_unit_weight(std::vector<Trial> acceptable) {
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
      if (is_effect(acceptable[k].effect, Effect::density) || any_agrees) {
        d_.messages.push_back("rejected " + acceptable[k].effect + ": " + why[k]);
        continue;
      }
      if (unexplained.empty()) unexplained = why[k];
    }
    consistent.push_back(std::move(acceptable[k]));
  }
  if (!unexplained.empty())
    d_.messages.push_back("the measured bulk unit weight agrees with no candidate (" + unexplained +
                          "): the measured pile differs from the simulated ones; not used to choose");
  return consistent;
}

// A tie is tested by fitting the tied candidates together (an encompassing test): when one keeps
// its significance there and every rival falls below min_significance, the rivals were proxies of
// it (a lag mimics a gain on a rising force) and it is chosen (`ties` keeps it alone, and the
// reason is returned). Two that scale the forces alike (a gain and a denser soil) share the
// evidence in the joint fit, neither stays significant, and the tie stands.
std::optional<std::string> DiagnosisStages::resolve_tie_jointly(std::vector<const Trial*>& ties) {
  std::vector<std::string> joint = selected_terms_;
  for (const Trial* t : ties) joint.push_back(t->term);
  const ModelFit together = fit_terms(joint);
  std::vector<std::size_t> survivors;
  std::ostringstream joint_text;
  for (std::size_t k = 0; k < ties.size(); ++k) {
    const double z = new_parameter_significance(together, ties[k]->effect);
    joint_text << (k ? ", " : "") << ties[k]->effect << " " << fmt(z, 2) << " sigma";
    if (z > options_.min_significance) survivors.push_back(k);
  }
  d_.messages.push_back("the tied candidates fitted together: " + joint_text.str());
  if (survivors.size() != 1) return std::nullopt;
  const Trial* chosen = ties[survivors.front()];
  ties = {chosen};
  return "a joint fit with its rivals, where only it stays beyond " + fmt(options_.min_significance) + " sigma (" +
         joint_text.str() + ")";
}

void DiagnosisStages::report_ambiguity(const std::vector<const Trial*>& ties) {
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
    n.evidence = evidence_of(a_.measured, current_.prediction, t->fit.prediction, a_.phases);
    n.decided_by = "ambiguous";
    d_.effects.push_back(n);
  }
  msg << "these candidates explain the data equally well (BIC within " << fmt(options_.ambiguity_delta_bic)
      << " or RMS within " << fmt(100.0 * options_.ambiguity_rms_fraction) << " %):";
  for (std::size_t k = 0; k < amb.effects.size(); ++k)
    msg << (k ? ";" : "") << " " << amb.effects[k] << " (measure " << amb.separating_measurements[k] << ")";
  msg << ". The diagnosis does not pick one.";
  amb.message = msg.str();
  d_.ambiguity = amb;
}

void DiagnosisStages::name_effect(const Trial& best, bool decided_by_unit_weight,
                                  const std::optional<std::string>& tie_decided) {
  NamedEffect n;
  n.effect = best.effect;
  n.kind = find_effect(best.effect)->kind;
  n.parameters = effect_parameters(best.fit, best.effect);
  n.delta_bic = best.delta_bic;
  n.evidence = evidence_of(a_.measured, current_.prediction, best.fit.prediction, a_.phases);
  if (decided_by_unit_weight) {
    std::string why;
    unit_weight_check(best.effect, best.fit, &why);
    n.decided_by = "the measured bulk unit weight (" + why + ")";
  }
  if (tie_decided) n.decided_by += (n.decided_by.empty() ? "" : "; ") + *tie_decided;
  d_.effects.push_back(n);
  selected_.push_back(best.effect);
  selected_terms_.push_back(best.term);
  current_ = best.fit;
}

// One step of the forward selection: names the best candidate, or reports a tie; false when the
// selection ends
bool DiagnosisStages::selection_step(std::size_t step) {
  std::vector<Trial> acceptable = acceptable_trials(step);
  const std::size_t acceptable_count = acceptable.size();
  const std::vector<Trial> consistent = [&] {
    std::vector<Trial> kept = consistent_with_unit_weight(std::move(acceptable));
    std::sort(kept.begin(), kept.end(), [](const Trial& x, const Trial& y) { return x.delta_bic > y.delta_bic; });
    return kept;
  }();
  if (consistent.empty()) return false;
  std::vector<const Trial*> ties;
  for (const Trial& t : consistent)
    if (t.delta_bic >= consistent.front().delta_bic - options_.ambiguity_delta_bic ||
        t.fit.score_rms() <= (1.0 + options_.ambiguity_rms_fraction) * consistent.front().fit.score_rms())
      ties.push_back(&t);
  const bool decided_by_unit_weight = consistent.size() < acceptable_count;
  std::optional<std::string> tie_decided;
  if (ties.size() > 1 && options_.resolve_ties_jointly) tie_decided = resolve_tie_jointly(ties);
  if (ties.size() > 1) {
    report_ambiguity(ties);
    return false;
  }
  name_effect(*ties.front(), decided_by_unit_weight, tie_decided);
  return true;
}

void DiagnosisStages::forward_selection() {
  current_ = *d_.baseline_fit;
  for (std::size_t step = 0; step < options_.max_effects; ++step)
    if (!selection_step(step)) break;
  d_.selected_fit = current_;
  // later joins refit earlier parameters: report the final model's values
  for (NamedEffect& n : d_.effects) {
    if (is_effect(n.effect, Effect::spikes) || (is_effect(n.effect, Effect::time_lag) && !a_.aligned_by_path) ||
        n.decided_by == "ambiguous")
      continue;
    n.parameters = effect_parameters(current_, n.effect);
  }
}

// Each candidate's detection limit: from its screening fit where it was screened, otherwise
// (instrumental, no run needed) from its fit alone; the trajectory's time lag from its scatter
void DiagnosisStages::collect_detection_limits(const std::vector<std::string>& names) {
  auto add = [&](const std::string& effect, const ParameterEstimate& p) {
    const EffectInfo* info = find_effect(effect);
    const double limit = options_.min_significance * p.sigma;
    // a limit past both ends of the range a fit may take: no value there can be told
    const bool whole_range = info && info->max > info->min && p.baseline - limit <= info->min &&
                             p.baseline + limit >= info->max;
    d_.detection_limits.push_back({effect, p.name, p.unit, p.baseline, limit, whole_range});
  };
  for (const std::string& name : names) {
    const EffectInfo* info = find_effect(name);
    if (!info || name == "spikes") continue;
    const auto screened = std::find_if(d_.screening.begin(), d_.screening.end(),
                                       [&](const CandidateResult& r) { return r.effect == name && r.fit; });
    if (screened != d_.screening.end() && name != "sensor_offset") {
      for (const ParameterEstimate& p : screened->fit->parameters) add(name, p);
    } else if (info->kind == EffectKind::instrumental && (name != "time_lag" || a_.aligned_by_path)) {
      for (const ParameterEstimate& p : fit_terms({name}).parameters) add(name, p);
    } else if (info->kind == EffectKind::physical) {
      const auto r = std::find_if(d_.screening.begin(), d_.screening.end(),
                                  [&](const CandidateResult& c) { return c.effect == name; });
      d_.limits_missing.push_back(name + ": " + (r != d_.screening.end() ? r->status
                                                                        : std::string("not screened (its probe runs: "
                                                                                      "--detection-limits)")));
    }
  }
}

// the scene overrides of a fit's physical parameters at their fitted values
std::vector<std::string> DiagnosisStages::physical_overrides(const ModelFit& fit) const {
  std::vector<std::string> out;
  for (const ParameterEstimate& p : fit.parameters)
    if (const EffectInfo* e = find_effect(p.name); e && e->kind == EffectKind::physical)
      out.push_back(scene_override(*e, p.value, scene_key_value(*e, input_.scene_values)));
  return out;
}

Record DiagnosisStages::run_on_new_pile(std::size_t pile, const std::vector<std::string>& overrides) {
  std::vector<std::string> request = input_.confirmation_piles[pile];
  request.insert(request.end(), overrides.begin(), overrides.end());
  auto found = new_pile_runs_.find(request);
  if (found == new_pile_runs_.end()) found = new_pile_runs_.emplace(request, simulate(request)).first;
  return found->second;
}

// each confirmation pile's run without and with the effect (the runs at the two models'
// physical values), the models' instrumental terms applied at their fitted values
std::vector<PilePredictions> DiagnosisStages::new_pile_predictions(const ModelFit& without, const ModelFit& with) {
  const std::vector<std::string> before = physical_overrides(without), after = physical_overrides(with);
  std::vector<std::vector<std::string>> batch;
  for (const auto& pile : input_.confirmation_piles)
    for (const auto* overrides : {&before, &after}) {
      batch.push_back(pile);
      batch.back().insert(batch.back().end(), overrides->begin(), overrides->end());
    }
  prepare(batch);
  std::vector<PilePredictions> out;
  for (std::size_t p = 0; p < input_.confirmation_piles.size(); ++p)
    out.push_back({with_instrumental_terms(run_on_new_pile(p, before), without),
                   with_instrumental_terms(run_on_new_pile(p, after), with)});
  return out;
}

// Without a simulator the effects are instrumental: each replicate in turn is the new pile,
// both models refitted on the mean of the others and applied to it
std::vector<PilePredictions> DiagnosisStages::left_out_predictions(const std::vector<std::string>& without_terms,
                                                                   const std::vector<std::string>& with_terms) const {
  std::vector<PilePredictions> out;
  const std::vector<Record>& runs = a_.replicates;
  for (std::size_t left = 0; left < runs.size(); ++left) {
    std::vector<Record> others = runs;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(left));
    const Record centre = band_from_replicates(others, BandKind::mean_std).centre_record();
    ModelContext context = context_;
    context.centre = &centre;
    const Record without = without_terms.empty() ? runs[left]
                                                 : with_instrumental_terms(runs[left], fit_effect_model(context, without_terms));
    out.push_back({without, with_instrumental_terms(runs[left], fit_effect_model(context, with_terms))});
  }
  return out;
}

// Each effect the selection chose, in the order it joined, against the model before it: on
// the confirmation piles (or, without a simulator, each replicate left out in turn)
void DiagnosisStages::confirm_selection() {
  if (!options_.confirm_on_new_piles || selected_.empty()) return;
  const bool simulated = static_cast<bool>(input_.simulator);
  if ((simulated && input_.confirmation_piles.empty()) || (!simulated && a_.replicates.size() < 3)) {
    d_.messages.push_back("the named effects were not confirmed on new piles: " +
                          std::string(simulated ? "no confirmation piles were given" : "fewer than 3 baseline runs"));
    return;
  }
  std::vector<std::string> kept, kept_terms;
  ModelFit before = *d_.baseline_fit;
  for (std::size_t j = 0; j < selected_.size(); ++j) {
    const auto named = std::find_if(d_.effects.begin(), d_.effects.end(),
                                    [&](const NamedEffect& n) { return n.effect == selected_[j]; });
    // an offset on every cell that fails may hold on the cell it was named for alone (the
    // other cells' part absorbed something else, which the new piles do not share)
    std::vector<std::string> terms_tried{selected_terms_[j]};
    if (selected_terms_[j] == "sensor_offset")
      terms_tried.push_back("sensor_offset." + std::string(component_column(named->evidence.component)));
    for (const std::string& term : terms_tried) {
      std::vector<std::string> terms = kept_terms;
      terms.push_back(term);
      const ModelFit with = fit_effect_model(context_, terms);
      Confirmation c = confirm_on_piles(a_.measured, simulated ? new_pile_predictions(before, with)
                                                               : left_out_predictions(kept_terms, terms),
                                        a_.phases, chaos_, named->evidence.phase, named->evidence.component,
                                        options_.confirmation);
      c.effect = selected_[j];
      c.term = term;
      c.method = simulated ? std::to_string(c.piles) + " new piles"
                           : "each of the " + std::to_string(c.piles) + " baseline runs left out of the fit in turn";
      const bool confirmed = c.confirmed;
      d_.confirmations.push_back(std::move(c));
      if (!confirmed) continue;
      kept.push_back(selected_[j]);
      kept_terms.push_back(term);
      before = with;
      break;
    }
  }
  demote_unconfirmed(kept, kept_terms);
}

// the chosen effects the confirmation did not bear out become suspects; the model is the rest
void DiagnosisStages::demote_unconfirmed(const std::vector<std::string>& kept, const std::vector<std::string>& kept_terms) {
  for (const Confirmation& c : d_.confirmations) {
    if (c.confirmed) continue;
    d_.messages.push_back(c.term + " was chosen by the fit but not confirmed on " + c.method + ": " + c.reason);
    if (std::find(kept.begin(), kept.end(), c.effect) != kept.end()) continue;  // another term of it was
    const auto n = std::find_if(d_.effects.begin(), d_.effects.end(), [&](const NamedEffect& e) { return e.effect == c.effect; });
    if (n == d_.effects.end()) continue;  // already a suspect
    d_.messages.push_back(c.effect + " is a suspect, not a cause");
    d_.suspects.push_back(*n);
    d_.effects.erase(n);
  }
  selected_ = kept;
  selected_terms_ = kept_terms;
  current_ = kept.empty() ? *d_.baseline_fit : fit_terms(kept_terms);
  d_.selected_fit = current_;
  for (NamedEffect& n : d_.effects)
    if (std::find(kept.begin(), kept.end(), n.effect) != kept.end()) n.parameters = effect_parameters(current_, n.effect);
}

// Each physical candidate's profile, the record's confirmed instrumental terms refitted at
// every value (options.profiles: a campaign's joint fit)
void DiagnosisStages::collect_profiles() {
  if (!options_.profiles) return;
  auto model = std::make_shared<RecordModel>(a_, centre_, weights_, chaos_, responses_, context_);
  std::vector<std::string> nuisance;
  for (std::size_t k = 0; k < selected_.size(); ++k)
    if (find_effect(selected_[k])->kind == EffectKind::instrumental) nuisance.push_back(selected_terms_[k]);
  for (const CandidateResult& c : d_.screening) {
    if (c.kind != EffectKind::physical || !c.fit) continue;
    std::vector<std::string> terms{c.effect};
    terms.insert(terms.end(), nuisance.begin(), nuisance.end());
    const ModelFit fit = fit_terms(terms);
    d_.profiles.push_back(make_profile(model, c.effect, nuisance, *parameter(fit, c.effect)));
  }
}

// The selected model's forces; with physical effects among them and confirmation asked for, a
// full run at their fitted values on every probe pile (the instrumental terms refitted on it)
Record DiagnosisStages::extend_and_confirm() {
  std::vector<std::string> physical;
  for (const std::string& s : selected_)
    if (find_effect(s)->kind == EffectKind::physical) physical.push_back(s);
  for (const std::string& s : physical) {
    const EffectInfo& e = *find_effect(s);
    d_.extended_overrides.push_back(scene_override(e, parameter(current_, s)->value, scene_key_value(e, input_.scene_values)));
  }
  if (physical.empty() || !options_.confirm || !input_.simulator) return current_.prediction;
  // on every probe pile, the mean difference from its reference added to the centre; the
  // runs' mean is the reference of every pile when one of the effects makes other grains
  const EffectInfo* unpaired = nullptr;
  for (const std::string& s : physical)
    if (find_effect(s)->other_grains) unpaired = find_effect(s);
  std::vector<std::vector<std::string>> batch;
  for (std::size_t p = 0; p < piles_.size(); ++p) batch.push_back(on_pile(p, d_.extended_overrides));
  prepare(batch);
  Record reference_run = centre_;
  const double share = 1.0 / static_cast<double>(piles_.size());
  for (std::size_t p = 0; p < piles_.size(); ++p) {
    const Record delta = force_difference(simulate(on_pile(p, d_.extended_overrides)),
                                          reference_for(unpaired ? *unpaired : *find_effect(physical.front()), p));
    for (Component c : centre_.components())
      if (delta.has(c))
        for (std::size_t i = 0; i < centre_.size(); ++i) reference_run.force(c)[i] += share * delta.force(c)[i];
  }
  // the selected instrumental terms, refitted on the confirmed forces
  std::vector<std::string> instrumental;
  for (std::size_t k = 0; k < selected_.size(); ++k)
    if (find_effect(selected_[k])->kind == EffectKind::instrumental) instrumental.push_back(selected_terms_[k]);
  ModelContext confirmed{&a_.measured, &reference_run, {}, options_.max_lag_s, 41};
  confirmed.weights = &weights_;
  confirmed.chaos = context_.chaos;
  const ModelFit refit = fit_effect_model(confirmed, instrumental);
  std::ostringstream note;
  note << "confirmed by a full run at " << d_.extended_overrides.front()
       << (d_.extended_overrides.size() > 1 ? " (and the others)" : "") << ": RMS " << fmt(refit.rms_N())
       << " N, the interpolated model predicted " << fmt(current_.rms_N()) << " N";
  d_.messages.push_back(note.str());
  return refit.prediction;
}

// the extended model's forces, their errors and their comparison with the measurement
void DiagnosisStages::finish(const Record& extended) {
  d_.extended = extended;
  d_.errors = error_cells(a_.measured, centre_, extended, a_.phases);
  ScatterBand band = a_.band;
  band.centre_N = extended.force_N;
  for (Component c : kAllComponents)
    if (!band.half_width_N[static_cast<std::size_t>(c)].empty() && extended.force(c).empty())
      band.centre_N[static_cast<std::size_t>(c)] = a_.band.centre_N[static_cast<std::size_t>(c)];
  d_.extended_comparison = compare(a_.measured, band, a_.phases, a_.noise_sigma_N, options_.significance, a_.measured_series);
}

// the verdict, and the notes that qualify it
void DiagnosisStages::conclude(bool spikes_or_lag) {
  const bool named = std::any_of(d_.effects.begin(), d_.effects.end(),
                                 [](const NamedEffect& n) { return !is_effect(n.effect, Effect::spikes); });
  d_.verdict = named || spikes_or_lag ? Verdict::cause_found : Verdict::unexplained_residual;
  const std::size_t unexamined = static_cast<std::size_t>(std::count_if(
      d_.screening.begin(), d_.screening.end(),
      [](const CandidateResult& r) { return r.kind == EffectKind::physical && !r.fit; }));
  if (unexamined > 0 && (named || d_.verdict == Verdict::unexplained_residual))
    d_.messages.insert(d_.messages.begin(), std::to_string(unexamined) + " physical candidate(s) were not examined (see "
                                            "below): the named cause is only the best of those that were");
  if (named && d_.extended_comparison && d_.extended_comparison->any_significant)
    d_.messages.push_back("after the extension some phase/component differences still stand out of the scatter");
}

Diagnosis DiagnosisStages::run() {
  d_.baseline_comparison =
      compare(a_.measured, a_.band, a_.phases, a_.noise_sigma_N, options_.significance, a_.measured_series);
  const std::optional<NamedEffect> spikes = spikes_effect(a_, options_);
  const std::optional<NamedEffect> time_lag = time_lag_effect(a_, options_, d_);
  if (time_lag) d_.effects.push_back(*time_lag);
  context_.effective_fraction = effective_fraction(a_, chaos_, scored_samples(context_), weights_);
  d_.baseline_fit = fit_effect_model(context_, {});
  d_.extended = centre_;
  if (spikes) d_.effects.push_back(*spikes);
  std::vector<std::string> names = input_.candidates;
  if (names.empty())
    for (const EffectInfo& e : effect_catalogue()) names.push_back(e.name);
  if (!d_.baseline_comparison.any_significant) {
    d_.verdict = spikes || time_lag ? Verdict::cause_found : Verdict::no_significant_discrepancy;
    d_.messages.push_back("the measurement lies within the baseline's scatter and the noise: no candidate is fitted");
    if (options_.detection_limits || options_.profiles) {
      prepare(screening_runs(names));
      for (const std::string& name : names) screen_candidate(name);
    }
    collect_detection_limits(names);
    collect_profiles();
    finish(centre_);
    return std::move(d_);
  }
  prepare(screening_runs(names));
  for (const std::string& name : names) screen_candidate(name);
  collect_detection_limits(names);
  forward_selection();
  confirm_selection();
  collect_profiles();
  finish(extend_and_confirm());
  conclude(spikes || time_lag);
  return std::move(d_);
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::cause_found: return "cause found";
    case Verdict::unexplained_residual: return "unexplained residual";
    case Verdict::no_significant_discrepancy: break;
  }
  return "no significant discrepancy";
}

Diagnosis diagnose(const DiagnosisInput& input, const DiagnosisOptions& options) {
  DiagnosisStages stages(input, options);
  return stages.run();
}

}  // namespace analysis
