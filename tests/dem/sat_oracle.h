// A slow, simple reference for contact detection: the separating-axis test
// over the face normals of both bodies and every edge-by-edge cross product.
// It shares no code with the fast path (no support functions, no GJK): it
// projects every vertex on every candidate axis.
#pragma once

#include <vector>

#include "dem/convex_polyhedron.h"

namespace dem::test {

struct SatAxis {
  Vec3 normal;     // unit, oriented from A to B
  double depth_m;  // overlap of the projections along it (negative: a gap)
};

struct SatResult {
  bool touching = false;    // no candidate axis separates the bodies
  double depth_m = 0.0;     // smallest overlap over the axes (touching only)
  Vec3 normal = Vec3::Zero();  // an axis attaining it (touching only)
  std::vector<SatAxis> axes;   // every candidate axis, for tie handling
};

// a, b: bodies in world coordinates; b is additionally moved by b_offset_m.
SatResult sat_query(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& b_offset_m = Vec3::Zero());

// overlap of the projections of a and b (b moved by b_offset_m) along n (A to B):
// max_A x.n - min_B x.n
double sat_overlap_along(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& n,
                         const Vec3& b_offset_m = Vec3::Zero());

}  // namespace dem::test
