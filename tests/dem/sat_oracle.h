// A slow, simple reference for contact detection (the separating-axis test
// over the face normals of both bodies and every edge-by-edge cross product)
// and the judging of a result against it.
//
// It shares no code with the fast path (no support functions, no GJK): it
// projects every vertex on every candidate axis.
#pragma once

#include <string>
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
  std::vector<SatAxis> axes;   // every candidate axis in both orientations, for tie handling
};

// a, b: bodies in world coordinates; b is additionally moved by b_offset_m.
SatResult sat_query(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& b_offset_m = Vec3::Zero());

// overlap of the projections of a and b (b moved by b_offset_m) along n (A to B):
// max_A x.n - min_B x.n
double sat_overlap_along(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& n,
                         const Vec3& b_offset_m = Vec3::Zero());

// Tolerances of the comparison. The fast path returns the gap evaluated
// exactly (to round-off) along its own normal, so a depth error comes from a
// normal error theta times the lever arm of the supporting features (<= body
// size, 0.6 m for a plate): GJK ends on exact features or at a relative 1e-14
// of |v|^2, which bounds theta near 1e-7 rad. Round-off on world coordinates
// of ~1 m is ~1e-16 m. 1e-8 m is 1e-6 of a 10 mm particle and ~1e-3 of a
// realistic DEM overlap.
constexpr double kDepthTolM = 1e-8;
constexpr double kAngleTolRad = 1e-6;

// A result judged against the oracle. A normal is accepted if it is within
// kAngleTolRad of an oracle axis whose depth is within kDepthTolM of the
// smallest: near-ties between candidate axes have more than one right answer.
struct Check {
  bool ok = true;
  std::string why;
  double depth_err_m = 0.0;
  double angle_err_rad = 0.0;
};

Check compare(const SatResult& o, bool touching, double gap_m, const Vec3& normal);

// counts and worst errors over many checks
struct Tally {
  int pairs = 0, touching = 0, failures = 0;
  double worst_depth_m = 0.0, worst_angle_rad = 0.0;
  void add(const Check& c, bool t);
  std::string str() const;
};

}  // namespace dem::test
