#include "analysis/sample_weights.h"

#include <algorithm>
#include <cmath>

#include "analysis/prediction_band.h"

namespace analysis {

SampleWeights sample_weights(const AlignedComparison& a, const SampleWeightOptions& options) {
  SampleWeights out;
  if (a.replicates.size() < 2) return out;  // no scatter known: every sample the same
  const ChaosProfile profile = chaos_profile(a);
  double sum = 0.0, count = 0.0;
  for (std::size_t ci = 0; ci < 3; ++ci) {
    const std::vector<double>& v = profile.variance[ci];
    if (v.empty()) continue;
    const double noise2 = a.noise_sigma_N[ci] * a.noise_sigma_N[ci];
    const double floor = std::max(a.noise_sigma_N[ci], options.min_sigma_N);
    const std::size_t samples = v.size();
    std::vector<double>& w = out[ci];
    w.resize(samples);
    for (std::size_t i = 0; i < samples; ++i) {
      const std::size_t lo = i >= options.half_window ? i - options.half_window : 0;
      const std::size_t hi = std::min(samples, i + options.half_window + 1);
      const double chaos = *std::max_element(v.begin() + static_cast<std::ptrdiff_t>(lo),
                                             v.begin() + static_cast<std::ptrdiff_t>(hi)) -
                           noise2;
      w[i] = 1.0 / (chaos + floor * floor);
      sum += w[i];
      count += 1.0;
    }
  }
  if (count > 0.0)
    for (std::vector<double>& w : out)
      for (double& x : w) x *= count / sum;
  return out;
}

ChaosProfile chaos_profile(const AlignedComparison& a) {
  ChaosProfile out;
  const std::size_t replicates = a.replicates.size();
  if (replicates < 2) return out;
  const auto n = static_cast<double>(replicates);
  const double scale = new_draws_variance_factor(replicates, a.measured_records) / (n - 1.0);
  const std::size_t samples = a.measured.size();
  for (Component c : a.measured.components()) {
    const auto ci = static_cast<std::size_t>(c);
    if (a.band.centre_N[ci].size() != samples) continue;
    std::vector<double>& v = out.variance[ci];
    std::vector<double>& cov = out.lag1_covariance[ci];
    v.assign(samples, a.noise_sigma_N[ci] * a.noise_sigma_N[ci]);
    cov.assign(samples, 0.0);
    for (const Record& r : a.replicates)
      for (std::size_t i = 0; i < samples; ++i) {
        const double d = r.force(c)[i] - a.band.centre_N[ci][i];
        v[i] += scale * d * d;
        if (i > 0) cov[i] += scale * d * (r.force(c)[i - 1] - a.band.centre_N[ci][i - 1]);
      }
  }
  return out;
}

double correlation_inflation(const ChaosProfile& chaos, const SampleWeights& weights,
                             const std::array<std::vector<double>, 3>& sensitivity,
                             const std::vector<std::size_t>& samples) {
  double c0 = 0.0, c1 = 0.0;
  for (std::size_t ci = 0; ci < 3; ++ci) {
    const std::vector<double>& j = sensitivity[ci];
    if (j.empty() || chaos.variance[ci].empty()) continue;
    auto a = [&](std::size_t i) {
      const double w = weights[ci].empty() ? 1.0 : weights[ci][i];
      return w * j[i] * j[i];
    };
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const std::size_t i = samples[k];
      c0 += a(i) * chaos.variance[ci][i];
      if (k > 0 && samples[k - 1] + 1 == i) c1 += std::sqrt(a(i) * a(i - 1)) * chaos.lag1_covariance[ci][i];
    }
  }
  const double rho = c0 > 0.0 ? std::clamp(c1 / c0, 0.0, 0.999) : 0.0;
  return (1.0 + rho) / (1.0 - rho);
}

}  // namespace analysis
