// Fitting a model of catalogue effects to a measurement:
//   prediction(t) = gain * [centre + sum_j delta_j(theta_j)](t - lag) + offset
// with the instrumental parameters present only when their effect is in the
// model, delta_j the physical responses (physical_response.h) and centre the
// baseline band's centre. Physical thetas are found by a grid search refined by
// Brent's method (Boost.Math; coordinate descent for two); gain, offsets and lag by
// fit_instrumental at each theta.
//
// Score: BIC on the effective sample count. The residuals of a DEM comparison
// are correlated in time (the measurement is one chaotic realisation), so with
// rho their lag-1 autocorrelation, n_eff = n (1 - rho)/(1 + rho) (rho of what a
// correct model leaves: the chaos of replicate runs plus the measurement noise,
// when given; otherwise of the model's own residuals) and
//   BIC = n_eff ln(RSS/n) + k ln(n_eff),
// k the number of fitted parameters. Two models are compared on one n_eff (the
// diagnosis takes the larger model's: diagnosis.cpp). RSS is taken over the same samples for
// every model (the grid less max_lag_s at each end), so scores compare.
// A mean physical response learnt on a few piles carries their chaos (physical_response.h:
// noise_variances), none at the model's value and more the further a probe lies from it. That
// chaos is no part of the true response, yet it adds its energy to the RSS at every other
// theta: a bowl around the model's value that draws the fit back to it and narrows its sigma
// (on the small dig a hidden rolling resistance of 0.2 was fitted 0.008 +- 0.014, a limit of
// 0.042 claimed). So RSS(theta) is taken less its expected share, sum w gain^2 var(delta(theta)),
// which makes it unbiased for the true response's RSS within the probes (beyond them the noise
// is held at the outermost probe's: physical_response.h).
// Uncertainty of a physical theta: 2 sigma^2 / RSS''(theta) x n/n_eff, as for
// the lag in instrumental_fit.h. With sample weights RSS is sum w r^2 and rho that of
// sqrt(w) r; the RMS reported stays the plain one, in N.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/instrumental_fit.h"
#include "analysis/physical_response.h"
#include "analysis/record.h"
#include "analysis/sample_weights.h"

namespace analysis {

struct ParameterEstimate {
  std::string name;  // "interface_friction", "sensor_offset.fx", ...
  double value = 0.0;
  double sigma = 0.0;
  double baseline = 0.0;  // the unmodified model's value
  std::string unit;
  bool extrapolated = false;  // physical: outside the simulated probe values
  // |value - baseline| / sigma
  double significance() const;
};

struct ModelFit {
  std::vector<std::string> effects;  // catalogue names, in the order added
  std::vector<ParameterEstimate> parameters;
  Record prediction;  // on the grid, forces only
  std::size_t samples = 0;  // residuals in the score (samples x components)
  double rss = 0.0;         // sum of w r^2 (w = 1 without weights)
  double unweighted_rss = 0.0;  // N^2, for rms_N
  double rho = 0.0;
  double effective_samples = 0.0;
  int k = 0;
  double bic = 0.0;
  double rms_N() const;      // plain RMS of the residuals (N)
  double score_rms() const;  // sqrt(rss / samples): the RMS the fit minimised (weighted, if weights)
};

struct ModelContext {
  const Record* measured = nullptr;  // on the grid
  const Record* centre = nullptr;    // baseline band centre, same grid
  std::map<std::string, const PhysicalResponse*> responses;  // physical effects available
  double max_lag_s = 0.3;
  int grid_points = 41;
  // n_eff / n for every model, e.g. from the replicates' own scatter (a correct
  // model leaves chaos and noise); 0: from each model's residuals
  double effective_fraction = 0.0;  // physical search grid over the catalogue range
  // weighted least squares (instrumental_fit.h, sample_weights.h); none: unweighted
  const SampleWeights* weights = nullptr;
  // with weights: each parameter's sigma inflated by the chaos's correlation as seen through
  // that parameter's sensitivity (correlation_inflation), not by one n_eff for all
  const ChaosProfile* chaos = nullptr;
};

// a time lag within 3 % of the fit's bound: the fit would have gone further, and the value
// stands in for something else (on the small dig, single records were fitted with 0.302 s
// where no lag was hidden and 0.295 s where 0.15 s was, beside a gain); never named
bool lag_at_its_bound(const ParameterEstimate& p, double max_lag_s);

// Throws std::invalid_argument for an unknown or unavailable effect.
ModelFit fit_effect_model(const ModelContext& context, const std::vector<std::string>& effects);

// The same model with its physical parameters held at `physical_values` (in the order of the
// physical effects among `effects`) and only the instrumental ones fitted; the held
// parameters' sigmas are 0 (a profile of the fit: campaign_diagnosis.h)
ModelFit fit_effect_model_at(const ModelContext& context, const std::vector<std::string>& effects,
                             const std::vector<double>& physical_values);

// the samples scored (indices into the grid)
std::vector<std::size_t> scored_samples(const ModelContext& context);

}  // namespace analysis
