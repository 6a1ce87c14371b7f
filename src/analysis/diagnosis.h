// Naming the cause of a disagreement (issue 4, `bucketdem diagnose`):
//
//   1. significance: the measurement against the baseline band (comparison.h).
//      Within the scatter and the noise -> "no significant discrepancy".
//   2. spikes: named when the Hampel filter replaced more samples than Gaussian
//      noise or the model's own transients explain (named above expected + 4 sqrt + 1),
//      or when two or more are larger than any random transient of the replicates, at
//      times where none has one (model_transients.h).
//      time_lag: measurement and runs are zeroed at their force contact, so a lag
//      between the force and trajectory channels shows as a shifted trajectory
//      (approach and start of the push, where the motion is prescribed); the
//      replicates' own shifts are its scatter; named beyond min_significance sigma.
//   3. screening: each candidate alone. Instrumental ones are fitted to the
//      baseline centre directly; a physical one is simulated at its probe values
//      on each probe pile (physical_response.h), its response averaged over the
//      piles and interpolated, and its parameter fitted; the sigma adds how far the
//      fit moves with the pile the response was learnt on (response_scatter.h). An effect
//      whose probes make other grains (particle_size) is probed against the runs' mean,
//      not a re-simulated reference of the same seed, which would share nothing with it. Score: BIC on effective samples (effect_model_fit.h);
//      weighted fits (the default, sample_weights.h) take the likelihood gain from the
//      new parameters' Wald statistic, their sigmas at least the pile scatter (pile_scatter.h).
//      sensor_offset is tried on all cells and on each cell alone.
//   4. forward selection, up to max_effects: the candidate that lowers the BIC
//      most joins when it lowers it by more than selection_delta_bic (10: "very
//      strong" on Kass & Raftery's scale), its parameter lies more than
//      min_significance sigma from the baseline value and it lowers the RMS by
//      min_rms_reduction. n_eff comes from the replicates' chaos plus the noise. Candidates within
//      ambiguity_delta_bic (2) of the best are a tie: a side measurement decides
//      it when one exists (density changes the pile's bulk unit weight by
//      rho/rho0, the instrumental effects leave it alone), otherwise the
//      diagnosis fits the tied candidates together: one that stays significant there while
//      every rival falls below min_significance is chosen (the rivals were its proxies);
//      otherwise it says which candidates tie and what measurement would separate them,
//      and names none.
//   5. extension: the selected physical values are simulated once more on each
//      probe pile (full runs at the fitted values) and the extended model's forces
//      are the centre plus their mean difference from the piles' references; its
//      error per phase and component is compared with the baseline's.
//   6. confirmation on new piles (confirmation.h): each chosen effect, its parameters fixed,
//      must lower the error it was named for on piles the fit never saw and make no cell
//      worse beyond their scatter; otherwise it is a suspect, not a cause.
//   Nothing explains what stands out -> "unexplained residual".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/aligned_comparison.h"
#include "analysis/comparison.h"
#include "analysis/confirmation.h"
#include "analysis/effect_catalogue.h"
#include "analysis/effect_model_fit.h"
#include "analysis/effect_profile.h"
#include "analysis/measured_metadata.h"
#include "analysis/metrics.h"
#include "analysis/physical_response.h"

namespace analysis {

struct DiagnosisOptions {
  double selection_delta_bic = 10.0;
  double ambiguity_delta_bic = 2.0;
  // or fitted RMS within 2 %: a physical response is learnt from single chaotic
  // runs, whose own scatter moves the fitted RMS by a fraction of a per cent
  // (measured on the surrogate: density vs gain 3.707 vs 3.695 N), so closer than
  // that is a tie (distinct candidates differed by >= 3 % in the tests)
  double ambiguity_rms_fraction = 0.02;
  // a tie is fitted jointly; the one candidate that stays beyond min_significance there is
  // chosen (the others were its proxies). false: every tie is reported as ambiguous
  bool resolve_ties_jointly = true;
  // a candidate joins only if it also lowers the fitted RMS by this fraction: an
  // effect that improves the fit by less is not worth a model change, and residual
  // structure of that size comes from contact-time alignment and chaos
  double min_rms_reduction = 0.10;
  // or, weighted, lowers by that fraction the chaos-scaled RMS of one phase and component
  // whose baseline stands out: sqrt(mean r^2 / var) over the cell above this, var the
  // variance of one more pile plus the noise's (1 for a correct model). An effect confined
  // to a short phase (an offset seen in the quiet approach) moves the whole record's RMS by
  // a few per cent only (the shipped rig measurement: 1.1 % for a 6-sigma offset)
  double min_cell_standout = 2.0;
  double min_significance = 3.0;  // sigma
  // spikes are also named when this many measured transients are larger than every random
  // transient of the replicates, at times where none has one (model_transients.h)
  std::size_t min_spikes_beyond_model = 2;
  // weighted least squares, each sample by 1/(one more pile's variance + noise^2) from the
  // replicates (sample_weights.h), each parameter's sigma inflated by the chaos's correlation
  // seen through its own sensitivity; false: every sample the same, one n_eff for all.
  // Either way sigma is at least the pile scatter (pile_scatter.h).
  bool weighted = true;
  std::size_t max_effects = 2;
  double max_lag_s = 0.3;
  // relative standard uncertainty of a lab's bulk unit weight (a few %, from the
  // mass and volume of a filled box)
  double unit_weight_relative_sigma = 0.03;
  bool skip_unimplemented = true;  // physical keys `bucketdem run` does not read yet
  bool confirm = true;             // full re-run at the fitted physical values
  // every effect the selection names is confirmed on piles the fit never saw
  // (confirmation.h): failing, it is a suspect and not named
  bool confirm_on_new_piles = true;
  ConfirmationOptions confirmation;
  // a physical fit at the edge of its probes (at least extension_significance sigma from the
  // model's value) is probed one step further out on every probe pile, at most this often
  // (physical_response.h: next_probe_outward); each costs one run per probe pile
  std::size_t max_probe_extensions = 1;
  double extension_significance = 2.0;
  SignificanceOptions significance;
  // screen every candidate even when nothing stands out, for the detection limits of the
  // physical ones (their probe runs); the instrumental ones' limits cost no run and are
  // always given
  bool detection_limits = false;
  // keep each screened physical candidate's fit profile (Diagnosis::profiles), with the
  // instrumental terms the record's own diagnosis confirmed as its nuisance terms: what a
  // campaign fits jointly (campaign_diagnosis.h). Screens every candidate like detection_limits
  bool profiles = false;
};

struct DiagnosisInput {
  const AlignedComparison* aligned = nullptr;
  MeasuredMetadata metadata;                     // the measured pile's slope and unit weight
  std::optional<double> simulated_bulk_unit_weight_kN_m3;  // the baseline runs' pile (their mean)
  // how far one more pile's unit weight strays from that mean (std of the runs' values times
  // sqrt(1 + 1/n); 0: unknown): a candidate is judged against the measured unit weight
  // within this and the lab's uncertainty together
  double simulated_bulk_unit_weight_scatter_kN_m3 = 0.0;
  Simulator simulator;                           // empty: physical candidates are skipped
  RunBatch prepare_runs;                         // empty: each run is made when the simulator is called
  // the piles a physical candidate is probed on, each as overrides added to every run of it
  // (e.g. {"seed=2"}); their responses are averaged (response_scatter.h). Empty: one pile,
  // the simulator's own
  std::vector<std::vector<std::string>> probe_piles;
  // the piles of the confirmation (confirmation.h), e.g. {"seed=100001"}: none of the baseline
  // runs' or the probes'. Empty with a simulator: no confirmation; without one (instrumental
  // effects only), each replicate left out of the fit in turn is the new pile
  std::vector<std::vector<std::string>> confirmation_piles;
  std::vector<std::string> candidates;           // empty: the whole catalogue
  // the physical parameters' values in the baseline scene (default: catalogue baseline)
  std::vector<std::pair<std::string, double>> scene_values;
  AlignmentOptions alignment;                    // to align re-simulations like the baseline's
};

struct CandidateResult {
  std::string effect;
  // the model term fitted: the effect, or for sensor_offset the best of all cells together
  // and each cell alone ("sensor_offset.fz": a rig often mis-tares one cell)
  std::string term;
  EffectKind kind = EffectKind::instrumental;
  std::string status;  // "fitted", "skipped: ..."
  std::optional<ModelFit> fit;
  double delta_bic = 0.0;  // baseline BIC - this model's (positive: better)
  int runs = 0;            // simulations spent on it
};

struct Evidence {
  std::optional<Phase> phase;  // where the effect closes most of the gap
  Component component = Component::vertical;
  double mean_residual_N = 0.0;  // meas - baseline there (its sign: the simulation is too low when > 0)
  double rmse_baseline_N = 0.0;
  double rmse_extended_N = 0.0;
};

struct NamedEffect {
  std::string effect;
  EffectKind kind = EffectKind::instrumental;
  std::vector<ParameterEstimate> parameters;
  double delta_bic = 0.0;  // gained when it joined the model
  Evidence evidence;
  std::string decided_by;  // a side measurement that broke a tie, if any
};

struct Ambiguity {
  std::vector<std::string> effects;
  std::vector<std::string> separating_measurements;  // one per effect
  std::string message;
};

struct ErrorCell {
  std::optional<Phase> phase;
  Component component;
  double baseline_rmse_N = 0.0;
  double extended_rmse_N = 0.0;
  double gain_percent() const;
};

// The smallest departure of a catalogue parameter from the model's value that this diagnosis
// could name: min_significance sigma, sigma from the parameter's fit with at least the pile
// scatter (each baseline run as the measurement against the others' mean) and the response
// scatter, for this many records. Naming also asks a BIC gain, an RMS drop and the
// confirmation on new piles: effects this small are necessary, not sufficient.
struct DetectionLimit {
  std::string effect;     // catalogue name
  std::string parameter;  // "interface_friction", "sensor_offset.fz", ...
  std::string unit;
  double model_value = 0.0;
  double limit = 0.0;     // |departure| below this cannot be told from the scatter
  bool whole_range = false;  // the limit spans the catalogue's whole range of the parameter
};

// What a diagnosis concludes; its name (verdict_name) is what the reports print
enum class Verdict { no_significant_discrepancy, cause_found, unexplained_residual };
// "no significant discrepancy", "cause found", "unexplained residual"
const char* verdict_name(Verdict v);

struct Diagnosis {
  Verdict verdict = Verdict::no_significant_discrepancy;
  std::vector<NamedEffect> effects;
  // effects the selection chose that the confirmation on new piles did not bear out
  std::vector<NamedEffect> suspects;
  std::vector<Confirmation> confirmations;  // one per term confirmed, in the selection's order
  std::vector<DetectionLimit> detection_limits;
  std::vector<std::string> limits_missing;  // physical candidates without a limit, and why
  std::optional<Ambiguity> ambiguity;
  std::vector<CandidateResult> screening;  // every candidate alone
  std::optional<ModelFit> baseline_fit;
  std::optional<ModelFit> selected_fit;  // the model the selection ended with
  Record extended;                       // forces of the extended model, on the grid
  std::vector<std::string> extended_overrides;  // `--set` for the physical effects found
  std::vector<ErrorCell> errors;         // baseline vs extended, whole record then phases
  Comparison baseline_comparison;
  std::optional<Comparison> extended_comparison;
  int runs_spent = 0;
  // a parameter is named only this many sigma from its baseline value (options.min_significance):
  // with sigma from the scatter, the smallest effect this measurement and these runs can show
  double min_significance = 3.0;
  std::vector<std::string> messages;     // skipped candidates, notes
  std::vector<EffectProfile> profiles;   // options.profiles: one per physical candidate fitted
};

// What measures an effect directly (for ambiguity messages).
std::string separating_measurement(const std::string& effect);

Diagnosis diagnose(const DiagnosisInput& input, const DiagnosisOptions& options = {});

}  // namespace analysis
