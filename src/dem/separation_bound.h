// Skipping the detection of separated pairs, exactly.
//
// A pair whose quick test found a gap g > 0 along its cached normal n (or whose
// bounding spheres were apart by g) gets the same answer at every later step
// until its bodies have moved enough to close g: the support function of a
// vertex set along a fixed n changes by at most the largest displacement of a
// vertex, and the centre (inside the hull) by no more than that. Each particle
// therefore keeps a travel odometer: the sum over steps of the largest
// displacement of its computed world vertices and of its centre. While
// travel_a + travel_b has grown by less than g since the test, the quick test
// would again say "separated by the unchanged cached plane" (or "spheres
// apart"): the pair is not looked at, its plane cache is not touched (the
// quick test does not touch it either) and its last result stands. The State
// evolves bit for bit as without the skip.
//
// The odometer counts whole units of kTravelUnit_m in integers, so that
// summing many small steps loses nothing to round-off. Each step's increment is
// rounded up and gets one extra unit, which covers the round-off of the
// displacement itself and of the world vertices (~1e-16 of the coordinates: a
// unit of 1e-12 m is far above that for domains under a kilometre).
#pragma once

#include <cstdint>
#include <limits>

namespace dem {

inline constexpr double kTravelUnit_m = 1e-12;

// "never skip": below any odometer sum
inline constexpr std::int64_t kNoClearance = std::numeric_limits<std::int64_t>::min();

// the displacement of one step as odometer units, rounded up plus one; a
// non-finite or absurd displacement (> 1 km, a blow-up) counts as 1 km
std::int64_t travel_units(double displacement_m);

// how many odometer units the pair may travel before it must be tested again:
// the clearance (m, a gap or a sphere clearance computed from coordinates of
// magnitude up to coordinate_scale_m) minus a margin for the round-off of its
// computation now and at the later step, rounded down. <= 0 if no skip.
std::int64_t clearance_units(double clearance_m, double coordinate_scale_m);

}  // namespace dem
