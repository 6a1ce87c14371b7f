// Weights for least-squares fits of a measurement against runs: w_i = 1 / var_i, var_i
// the variance of one more pile about the replicates' mean at sample i plus the
// measurement's noise, var_i = (1 + 1/n) s_i^2 + sigma_n^2 (s_i the replicates' sample
// std; 1/K + 1/n when the measurement is the mean of K records on K piles, and sigma_n that
// mean's noise). The chaos of a dig is anything but uniform: the runs agree to the bit while the
// bucket is in the air and differ by tens of N while it cuts, so an unweighted fit lets
// the cut hide an offset that the approach shows plainly.
//
// s_i^2 is replaced by its largest value within +-half_window samples first: from n = 3-6
// replicates one sample's variance is itself uncertain by 60-80 %, and 1/var would chase
// the samples where the runs happened to agree; next to the first contact a mean over the
// window would also mix in the air's zeros and overweight the onset of the chaos.
// Normalised to a mean of 1 over all components and samples. One replicate: w = 1.
#pragma once

#include "analysis/aligned_comparison.h"
#include "analysis/instrumental_fit.h"

namespace analysis {

struct SampleWeightOptions {
  std::size_t half_window = 10;  // samples (0.1 s at 100 Hz)
  double min_sigma_N = 0.01;     // floor of sqrt(var): a noiseless record of agreeing runs
};

SampleWeights sample_weights(const AlignedComparison& aligned, const SampleWeightOptions& options = {});

// The chaos of one more pile (or of the mean of the measured records' K piles) about the
// replicates' mean, per component and sample: its
// variance (plus the noise's) and its covariance with the previous sample.
struct ChaosProfile {
  std::array<std::vector<double>, 3> variance, lag1_covariance;
};
ChaosProfile chaos_profile(const AlignedComparison& aligned);

// The variance inflation of a weighted least-squares estimate by the chaos's correlation in
// time, (1 + rho)/(1 - rho), with rho the lag-1 correlation of the residuals seen through the
// parameter's sensitivity J (d prediction / d parameter): a_i = w_i J_i^2,
//   rho = sum sqrt(a_i a_{i-1}) cov_i / sum a_i var_i.
// An offset (J = 1 everywhere, the weight in the quiet approach) gets the approach's nearly
// white noise; a gain or a friction (J zero in the air) the dig's correlated chaos. One
// correlation for the whole record would give the one the other's.
double correlation_inflation(const ChaosProfile& chaos, const SampleWeights& weights,
                             const std::array<std::vector<double>, 3>& sensitivity,
                             const std::vector<std::size_t>& samples);

}  // namespace analysis
