#include "analysis/sample_weights.h"

#include <algorithm>

namespace analysis {

SampleWeights sample_weights(const AlignedComparison& a, const SampleWeightOptions& options) {
  SampleWeights out;
  const std::size_t replicates = a.replicates.size();
  if (replicates < 2) return out;  // no scatter known: every sample the same
  const auto n = static_cast<double>(replicates);
  const double scale = (1.0 + 1.0 / n) / (n - 1.0);  // (1 + 1/n) x the sample variance's 1/(n - 1)
  const std::size_t samples = a.measured.size();
  double sum = 0.0, count = 0.0;
  for (Component c : a.measured.components()) {
    const auto ci = static_cast<std::size_t>(c);
    if (a.band.centre_N[ci].size() != samples) continue;
    std::vector<double> chaos(samples, 0.0);
    for (std::size_t i = 0; i < samples; ++i)
      for (const Record& r : a.replicates) {
        const double d = r.force(c)[i] - a.band.centre_N[ci][i];
        chaos[i] += scale * d * d;
      }
    // moving average over the window (prefix sums)
    std::vector<double> prefix(samples + 1, 0.0);
    for (std::size_t i = 0; i < samples; ++i) prefix[i + 1] = prefix[i] + chaos[i];
    const double noise = std::max(a.noise_sigma_N[ci], options.min_sigma_N);
    std::vector<double>& w = out[ci];
    w.resize(samples);
    for (std::size_t i = 0; i < samples; ++i) {
      const std::size_t lo = i >= options.half_window ? i - options.half_window : 0;
      const std::size_t hi = std::min(samples, i + options.half_window + 1);
      const double variance = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo) + noise * noise;
      w[i] = 1.0 / variance;
      sum += w[i];
      count += 1.0;
    }
  }
  if (count > 0.0)
    for (std::vector<double>& w : out)
      for (double& x : w) x *= count / sum;
  return out;
}

}  // namespace analysis
