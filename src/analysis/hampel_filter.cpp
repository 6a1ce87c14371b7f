#include "analysis/hampel_filter.h"

#include <algorithm>
#include <cmath>

#include "analysis/robust_statistics.h"

namespace analysis {

HampelResult hampel_filter(std::span<const double> values, const HampelOptions& options) {
  HampelResult result;
  result.values.assign(values.begin(), values.end());
  const std::size_t n = values.size();
  if (n < 3) return result;
  result.scale_floor = options.min_scale_N >= 0.0 ? options.min_scale_N : noise_sigma_from_differences(values);
  std::vector<double> window;
  for (std::size_t i = 0; i < n; ++i) {
    // the window shrinks at the ends rather than padding with invented values
    const std::size_t lo = i >= options.half_window ? i - options.half_window : 0;
    const std::size_t hi = std::min(n, i + options.half_window + 1);
    const std::span<const double> neighbourhood = values.subspan(lo, hi - lo);
    const double centre = median(neighbourhood);
    const double scale = std::max(robust_sigma(neighbourhood), result.scale_floor);
    if (std::abs(values[i] - centre) > options.threshold_sigmas * scale) {
      result.values[i] = centre;
      result.replaced.push_back(i);
    }
  }
  return result;
}

}  // namespace analysis
