#include "dem/separation_bound.h"

#include <cmath>

namespace dem {

std::int64_t travel_units(double displacement_m) {
  constexpr double kLargest_m = 1e3;
  if (!(displacement_m <= kLargest_m)) displacement_m = kLargest_m;  // NaN too
  // the relative round-off of |new - old| is a few 1e-16: 1e-9 is far above it
  return static_cast<std::int64_t>(std::ceil(displacement_m * (1.0 + 1e-9) / kTravelUnit_m)) + 1;
}

std::int64_t clearance_units(double clearance_m, double coordinate_scale_m) {
  // a gap from dot products of coordinates of size L is off by a few 1e-16 L
  // (each support, then the difference), at the test and at the later step
  // alike; 1e-12 of L and of the clearance is far above that
  const double margin_m = 1e-12 * (std::abs(coordinate_scale_m) + std::abs(clearance_m));
  const double usable_m = clearance_m - margin_m;
  if (!(usable_m > 0.0)) return 0;
  if (usable_m > 1.0) return static_cast<std::int64_t>(1.0 / kTravelUnit_m);  // a metre: never reached in a step
  return static_cast<std::int64_t>(std::floor(usable_m / kTravelUnit_m)) - 1;
}

}  // namespace dem
