// A complete search of the common plane of two overlapping polyhedra: the
// gap is largest along a face normal of the Minkowski difference B - A, and
// those are the face normals of A, the reversed face normals of B, and the
// cross products of the edge pairs whose arcs on the Gauss map cross (the
// other edge pairs give no face of B - A and are skipped without a support
// evaluation). Used for pairs without history that overlap, where a local
// climb of the gap may stop at a local maximum.
#pragma once

#include <algorithm>
#include <cstdint>

#include "dem/common_plane.h"
#include "dem/world_faces.h"

namespace dem {

// a face of B - A by the features that make it: a face of A (with B's lowest
// feature), a face of B (with A's highest), or an edge of A and an edge of B
struct MinkowskiFace {
  enum class Kind : std::int8_t { kNone, kFaceOfA, kFaceOfB, kEdges };
  Kind kind = Kind::kNone;
  std::int8_t a = -1;  // A's face, or A's edge (index into topology().edges)
  std::int8_t b = -1;  // B's face, or B's edge
};

struct AxisGap {
  Vec3 normal = Vec3::UnitZ();  // unit, A to B
  double gap_m = 0.0;           // min_B x.n - max_A x.n
  MinkowskiFace face;           // the face of B - A along normal
};

// The search's shortcut for B's edges (overlapping pairs): an edge of B farther
// than (R + depth)(1 + kEdgeReachMargin) from A's centre, R A's bounding radius,
// is skipped with all its pairs. steady_face.cpp relies on the same rule.
inline constexpr double kEdgeReachMargin = 1e-6;

// the squared distance (m^2) from c to the segment p0 + t d, t in [0, 1]
inline double squared_distance_to_segment(const Vec3& c, const Vec3& p0, const Vec3& d) {
  const double t = std::clamp((c - p0).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (c - p0 - t * d).squaredNorm();
}

// the direction of largest gap over all faces of B - A (exact for overlapping
// pairs; a lower bound of the distance for disjoint ones)
AxisGap max_gap_over_minkowski_faces(const PlacedConvex& a, const PlacedConvex& b);

// The same over the faces of B - A made of features of A that reach the height
// min_height_a_m along n and features of B that reach down to max_height_b_m.
// If B - A has a boundary point x with |x| <= R, then with
// min_height_a = min_B(x.n) - R and max_height_b = max_A(x.n) + R this misses
// no face of B - A nearer to the origin than R: the result is still exact for
// overlapping pairs, and positive for disjoint ones. Only faces with a gap
// above better_than_m are looked at; if none, the gap returned is -infinity.
// fa, fb: the world face planes of a and b.
// overlapping = true: the caller uses the result only once it has shown that the
// pair overlaps. Then the best face of B - A holds the foot of the perpendicular
// from the origin, so it is made of two features with points a, b within reach
// and |b - a| = its depth; edge pairs farther apart than the best depth so far
// are skipped unexamined (a separating face may then be missed).
AxisGap max_gap_over_minkowski_faces(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b,
                                     const WorldFaces& fb, const Vec3& n, double min_height_a_m,
                                     double max_height_b_m, double better_than_m, bool overlapping);

// One face of B - A, evaluated as the searches above evaluate it (the same bits
// of normal and gap): what a search would return if that face were its best.
// A pair of edges whose arcs no longer cross (or are parallel) is no face:
// the gap returned is -infinity.
AxisGap gap_of_minkowski_face(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b,
                              const WorldFaces& fb, const MinkowskiFace& face);

}  // namespace dem
