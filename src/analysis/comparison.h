// Measured vs simulated, allowing for the simulation's own scatter. DEM is
// chaotic: replicate runs with different pile seeds differ, and a difference
// from the measurement only counts when it stands out of that scatter and of
// the measurement noise.
//
// The band: per sample and component a centre c_i and half-width h_i, from
// replicate records (mean +- k std, or min..max) or given directly.
//
// The rule, per phase and component, with r_i = meas_i - c_i, sigma_n the
// measurement's white-noise level and tolerance tau_i = sqrt(h_i^2 + (k_n sigma_n)^2)
// (the band and the noise widen the tolerance in quadrature, both as ~2-sigma widths):
//   - offset:  |mean(r)| > mean(tau): the phase-mean difference lies outside the
//              average tolerance. Deliberately conservative: a per-sample width
//              is compared with a mean, so a flagged offset is well outside the scatter.
//              Or, with >= 2 replicates, |mean(r)| > T: the phase mean against the
//              scatter of the replicates' own phase means s_m (a mean over several
//              chaos correlation times can scatter less than a sample; a pile that holds
//              more gravel shifts the whole phase, though), T = sqrt((f s_m)^2 + (k_n sigma_n)^2)
//              with f s_m the half-width for a difference of means (prediction_band.h:
//              mean_difference_half_width; a series of >= 3 records brings its own scatter,
//              Welch) at coverage 1 - (1 - p) / m: m the cells judged (components x
//              (phases + whole record)), so that all m together pass a null measurement
//              with probability >= p (Bonferroni; p from mean_family_sigmas).
//   - shape:   the fraction of samples with |r_i| > tau_i exceeds
//              max_outside_fraction (0.25; a 2-sigma band leaves ~5% outside when
//              the measurement is just another realisation, min..max of 3 replicates ~50%:
//              use mean +- 2 std for few replicates).
// A difference is significant if either holds; `reason` says which.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "analysis/metrics.h"
#include "analysis/phases.h"
#include "analysis/record.h"

namespace analysis {

struct ScatterBand {
  std::vector<double> time_s;
  std::array<std::vector<double>, 3> centre_N;      // indexed by Component; empty if absent
  std::array<std::vector<double>, 3> half_width_N;  // >= 0
  std::size_t replicates = 0;
  // the replicate records on the band's times (empty for a single run or a band given
  // directly) and how many more draws the band holds the mean of: the phase-mean rule
  std::vector<Record> members;
  std::size_t new_draws = 1;
  // of a prediction band: the share of new draws (or means of new_draws) it holds; 0: another kind
  double coverage = 0.0;

  // the centre as a record (forces only), for metrics
  Record centre_record() const;
};

enum class BandKind { mean_std, prediction, min_max };

// From replicate simulated records on identical times. mean_std: centre = mean,
// half-width = k x sample std (needs >= 2 replicates); prediction: centre = mean,
// half-width = the width that holds the next realisation as often as +-k sigma hold a
// Gaussian draw (prediction_band.h: t quantile x sqrt(1 + 1/n) x std; 5.23 std for
// k = 2 and 3 replicates, 2.86 for 6, -> 2 for many; with new_draws > 1, the width that
// holds the mean of that many more realisations); min_max: centre = mid-range, half-width =
// half the range (k unused).
ScatterBand band_from_replicates(std::span<const Record> replicates, BandKind kind = BandKind::prediction,
                                 double k = 2.0, std::size_t new_draws = 1);
// A single run: zero width (only the measurement noise is tolerated).
ScatterBand band_from_single(const Record& simulated);

struct SignificanceOptions {
  double noise_sigmas = 2.0;         // k_n
  double max_outside_fraction = 0.25;
  // the phase-mean rule's family coverage in Gaussian sigmas (2: all cells together pass a
  // null measurement 95 % of the time); 0 switches the rule off (the per-sample rule alone)
  double mean_family_sigmas = 2.0;
};

struct ComponentComparison {
  std::optional<Phase> phase;  // nullopt: whole record
  Component component;
  std::size_t samples = 0;
  double mean_residual_N = 0.0;   // mean(meas - centre)
  double mean_tolerance_N = 0.0;  // mean(tau)
  double phase_mean_tolerance_N = 0.0;  // T; 0: not judged (fewer than two replicates)
  double outside_fraction = 0.0;
  bool significant = false;
  std::string reason;  // "offset", "shape", "offset and shape" or ""
};

struct Comparison {
  MetricsTable metrics;  // simulated = the band's centre
  std::vector<ComponentComparison> components;  // whole record first, then per phase
  bool any_significant = false;
  const ComponentComparison* find(std::optional<Phase> phase, Component c) const;
};

// measured on the band's times (1e-9 s); noise_sigma_N per component, e.g. from preprocess().
// measured_series: the records whose mean `measured` is, on the same times (a series); from
// three on, their own scatter is the measurement's in the phase-mean rule (Welch), otherwise
// the runs' stands for it.
Comparison compare(const Record& measured, const ScatterBand& band, const PhaseSegmentation& phases,
                   const PerComponent& noise_sigma_N, const SignificanceOptions& options = {},
                   std::span<const Record> measured_series = {});

}  // namespace analysis
