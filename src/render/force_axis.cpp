#include "render/force_axis.h"

#include <algorithm>
#include <cmath>

namespace render {

std::array<double, 2> starting_force_range_N(double expected_peak_N) {
  const double peak = std::isfinite(expected_peak_N) ? std::max(1.0, expected_peak_N) : 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(peak)));
  double nice = 10.0 * decade;
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * decade >= peak * (1.0 - 1e-12)) {
      nice = m * decade;
      break;
    }
  return {-nice / 5.0, nice};
}

std::array<double, 2> grow_force_range_N(std::array<double, 2> range_N, std::span<const ForceSample> series) {
  double lo = 0.0, hi = 0.0;
  for (const ForceSample& s : series) {
    if (std::isfinite(s.horizontal_N)) lo = std::min(lo, s.horizontal_N), hi = std::max(hi, s.horizontal_N);
    if (std::isfinite(s.vertical_N)) lo = std::min(lo, s.vertical_N), hi = std::max(hi, s.vertical_N);
  }
  auto& [bottom, top] = range_N;
  // doubling needs a side away from zero to start from
  const double span = std::max(1.0, top - bottom);
  if (top <= 0.0 && hi > top) top = span / 5.0;
  if (bottom >= 0.0 && lo < bottom) bottom = -span / 5.0;
  while (hi > top) top *= 2.0;
  while (lo < bottom) bottom *= 2.0;
  return range_N;
}

}  // namespace render
