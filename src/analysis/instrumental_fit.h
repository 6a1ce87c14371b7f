// Fitting the instrumental effects: given a reference (simulated) record and a
// measured one, find offset, gain and lag of
//   measured_c(t) = gain * reference_c(t - lag) + offset_c + noise
// by least squares. Offsets (one per component) and the gain are linear: their
// normal equations (at most 4 x 4) are solved by Eigen's QR; the lag by a 1-D
// search over [-max_lag_s, max_lag_s] on a grid of lag_step_s, refined by a
// parabola through the best three points.
//
// Uncertainties: sigma^2 = RSS/(n - p) from the residuals; the linear
// parameters' covariance is sigma^2 (A^T A)^-1; the lag's variance is
// 2 sigma^2 / RSS''(lag), the curvature of the profiled residual (gain and
// offsets refitted at each lag) taken over +-one sample. Both are inflated by
// n/n_eff, n_eff = n (1 - rho)/(1 + rho) with rho the residuals' lag-1
// autocorrelation: DEM residuals are correlated in time, and white-noise formulas
// would claim too much.
//
// Only measured samples whose t - lag lies within the reference for every lag
// searched enter, so all lags are compared on the same samples.
//
// Weights (optional, per component and measured sample, sample_weights.h): weighted
// least squares, RSS = sum w r^2, sigma^2 = RSS/(n - p) (the weights' scale is not
// assumed known). Samples where the runs agree (the bucket in the air) then pin an
// offset that the chaos of the dig would hide.
#pragma once

#include "analysis/record.h"

namespace analysis {

// per component (indexed by Component) and sample of a record: empty = weight 1
using SampleWeights = std::array<std::vector<double>, 3>;

struct InstrumentalFitOptions {
  bool fit_offset = true;
  bool fit_gain = true;
  bool fit_lag = true;
  double max_lag_s = 0.5;
  double lag_step_s = 0.0;  // 0: a quarter of the measured record's median step
  const SampleWeights* weights = nullptr;  // none: every sample counts the same
  // with fit_offset: which components get an offset (bit Component); a rig often mis-tares one cell
  unsigned offset_components = 0b111;
};

struct FittedValue {
  double value = 0.0;
  double sigma = 0.0;  // one standard uncertainty; 0 when not fitted
  bool fitted = false;
};

struct InstrumentalFit {
  std::array<FittedValue, 3> offset_N;  // indexed by Component
  FittedValue gain;                     // 1 when not fitted
  FittedValue lag_s;                    // 0 when not fitted
  std::size_t samples = 0;              // residuals used (all components)
  double effective_samples = 0.0;
  double rms_before_N = 0.0;            // measured - reference, no correction
  double rms_after_N = 0.0;             // with the fitted correction
};

// Components: those in both records. Throws std::invalid_argument when too few
// samples overlap or nothing is to be fitted.
InstrumentalFit fit_instrumental(const Record& reference, const Record& measured,
                                 const InstrumentalFitOptions& options = {});

// the single-effect fits of the catalogue
InstrumentalFit fit_sensor_offset(const Record& reference, const Record& measured);
InstrumentalFit fit_sensor_gain(const Record& reference, const Record& measured);  // gain alone
InstrumentalFit fit_time_lag(const Record& reference, const Record& measured, double max_lag_s = 0.5);

}  // namespace analysis
