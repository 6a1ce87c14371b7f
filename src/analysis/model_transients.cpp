#include "analysis/model_transients.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace analysis {

std::vector<Transient> transients(std::span<const double> times_s, std::span<const double> values,
                                  const HampelResult& filtered) {
  std::vector<Transient> out;
  std::size_t last = 0;
  for (std::size_t i : filtered.replaced) {
    const double size = values[i] - filtered.values[i];
    if (!out.empty() && i == last + 1) {  // the same event
      if (std::abs(size) > std::abs(out.back().size_N)) out.back() = {times_s[i], size};
    } else {
      out.push_back({times_s[i], size});
    }
    last = i;
  }
  return out;
}

namespace {

bool near_any(const Transient& t, std::span<const Transient> others, double coincidence_s) {
  return std::any_of(others.begin(), others.end(),
                     [&](const Transient& o) { return std::abs(o.time_s - t.time_s) <= coincidence_s; });
}

}  // namespace

ModelTransients transients_beyond_model(std::span<const std::vector<Transient>> measured,
                                        std::span<const std::vector<std::vector<Transient>>> replicates,
                                        std::span<const double> noise_sigma_N, double coincidence_s) {
  if (measured.size() != replicates.size() || measured.size() != noise_sigma_N.size())
    throw std::invalid_argument("transients_beyond_model: one list per force component");
  constexpr double kNoiseSigmas = 5.0;  // Gaussian noise beyond it: 6e-7 of the samples
  ModelTransients out;
  for (const std::vector<std::vector<Transient>>& runs : replicates)
    for (std::size_t k = 0; k < runs.size(); ++k)
      for (const Transient& t : runs[k]) {
        bool coincides = false;
        for (std::size_t j = 0; j < runs.size() && !coincides; ++j)
          coincides = j != k && near_any(t, runs[j], coincidence_s);
        if (!coincides) out.largest_random_transient_N = std::max(out.largest_random_transient_N, std::abs(t.size_N));
      }
  for (std::size_t c = 0; c < measured.size(); ++c)
    for (const Transient& t : measured[c]) {
      bool shown = false;
      for (const std::vector<Transient>& r : replicates[c]) shown = shown || near_any(t, r, coincidence_s);
      // the measured sizes carry the noise: beyond the largest random one by more than it makes
    const double least = out.largest_random_transient_N + kNoiseSigmas * noise_sigma_N[c];
      if (!shown && std::abs(t.size_N) > least) ++out.beyond_model;
    }
  return out;
}

}  // namespace analysis
