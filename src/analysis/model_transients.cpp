#include "analysis/model_transients.h"

#include <algorithm>
#include <cmath>

namespace analysis {

std::vector<Transient> transients(std::span<const double> times_s, std::span<const double> values,
                                  const HampelOptions& options) {
  const HampelResult filtered = hampel_filter(values, options);
  std::vector<Transient> out;
  for (std::size_t i : filtered.replaced) out.push_back({times_s[i], values[i] - filtered.values[i]});
  return out;
}

namespace {

bool near_any(const Transient& t, std::span<const Transient> others, double coincidence_s) {
  return std::any_of(others.begin(), others.end(),
                     [&](const Transient& o) { return std::abs(o.time_s - t.time_s) <= coincidence_s; });
}

}  // namespace

ModelTransients transients_beyond_model(std::span<const Transient> measured,
                                        std::span<const std::vector<Transient>> replicates, double noise_sigma_N,
                                        double coincidence_s) {
  constexpr double kNoiseSigmas = 5.0;  // Gaussian noise beyond it: 6e-7 of the samples
  ModelTransients out;
  for (std::size_t k = 0; k < replicates.size(); ++k)
    for (const Transient& t : replicates[k]) {
      bool coincides = false;
      for (std::size_t j = 0; j < replicates.size() && !coincides; ++j)
        coincides = j != k && near_any(t, replicates[j], coincidence_s);
      if (!coincides) out.largest_random_transient_N = std::max(out.largest_random_transient_N, std::abs(t.size_N));
    }
  for (const Transient& t : measured) {
    bool shown = false;
    for (const std::vector<Transient>& r : replicates) shown = shown || near_any(t, r, coincidence_s);
    const double least = std::max(out.largest_random_transient_N, kNoiseSigmas * noise_sigma_N);
    if (!shown && std::abs(t.size_N) > least) ++out.beyond_model;
  }
  return out;
}

}  // namespace analysis
