// Weights for least-squares fits of a measurement against runs: w_i = 1 / var_i, var_i
// the variance of one more pile about the replicates' mean at sample i plus the
// measurement's noise, var_i = (1 + 1/n) s_i^2 + sigma_n^2 (s_i the replicates' sample
// std). The chaos of a dig is anything but uniform: the runs agree to the bit while the
// bucket is in the air and differ by tens of N while it cuts, so an unweighted fit lets
// the cut hide an offset that the approach shows plainly.
//
// s_i^2 is averaged over +-half_window samples first: from n = 3-6 replicates one
// sample's variance is itself uncertain by 60-80 % and 1/var would chase it.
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

}  // namespace analysis
