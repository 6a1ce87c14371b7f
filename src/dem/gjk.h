// GJK distance between two convex vertex sets: the point of the Minkowski
// difference D = (B + offset) - A closest to the origin. Its length is the
// distance of the bodies (the shortest link), its direction the link's
// direction from A to B.
//
// The simplex is kept as vertex-index pairs, so a caller that only changes the
// offset of B (a virtual translation) can restart from the previous simplex.
#pragma once

#include <span>

#include "dem/types.h"

namespace dem {

// up to four vertex pairs (index into A, index into B) spanning the current simplex
struct GjkSimplex {
  int size = 0;
  int ia[4] = {0, 0, 0, 0};
  int ib[4] = {0, 0, 0, 0};
};

struct GjkResult {
  bool intersecting = false;  // origin in D (within round-off): the bodies overlap or touch
  double distance_m = 0.0;    // |closest|
  Vec3 closest_m = Vec3::Zero();    // closest point of D to the origin (B side minus A side)
  Vec3 witness_a_m = Vec3::Zero();  // closest point on A
  Vec3 witness_b_m = Vec3::Zero();  // closest point on B + offset
  int iterations = 0;
};

// a, b: world vertices (at most 32 each); offset_b_m: virtual translation of B;
// start_dir: used when the simplex is empty (a guess of the A-to-B direction);
// length_scale_m: a size of the bodies, for the absolute round-off thresholds.
GjkResult gjk_distance(std::span<const Vec3> a, std::span<const Vec3> b, const Vec3& offset_b_m,
                       const Vec3& start_dir, double length_scale_m, GjkSimplex& simplex);

}  // namespace dem
