// Contact detection between two convex polyhedra by the common plane (Cundall),
// found with the shortest link method and warm-started from the previous step.
//
// Conventions: the normal points from A to B. gap(n) = min_B(x.n) - max_A(x.n);
// the common plane maximises the gap over unit n. gap > 0: disjoint (the gap is
// the length of the shortest link); gap < 0: overlapping, -gap is the smallest
// penetration depth and n the direction that attains it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "dem/convex_polyhedron.h"
#include "dem/types.h"

namespace dem {

// The most vertices a shape may have: the contact kernels keep per-vertex bit masks and
// distance tables of this size. Shapes are checked where they are read (prototypes, tool
// meshes), so that a scene fails on loading, not in the middle of a run.
constexpr std::size_t kMaxShapeVertices = 32;

// Throws GeometryError ("N vertices; contact detection handles at most 32") for a shape
// with more than kMaxShapeVertices vertices.
void check_vertex_limit(const ConvexPolyhedron& shape);

// A convex body placed in the world: body-frame topology plus world vertices.
// world_vertices[i] == pose.to_world(scale * shape->vertices()[i]).
struct PlacedConvex {
  const ConvexPolyhedron* shape = nullptr;
  Pose pose;
  double scale = 1.0;
  std::span<const Vec3> world_vertices;
  // its world face planes (world_faces.h), where the caller keeps them per step;
  // empty: computed by each query that needs them
  std::span<const Vec3> world_face_normals{};
  std::span<const double> world_face_offsets_m{};
};

// What a pair remembers between steps: the last common-plane normal (A to B),
// and the vertex pairs of the last shortest link (GJK simplex, indices into A's
// and B's vertices), which lets the next climb restart GJK where it stopped
// (empty after a contact found without GJK: a pair still overlapping along its
// cached normal goes straight to the face search, docs/contact-detection.md).
// A default-constructed cache means "new pair".
struct PlaneCache {
  Vec3 normal = Vec3::Zero();
  bool valid = false;
  std::int8_t link_size = 0;  // 0 to 3 vertex pairs
  std::int8_t link_a[3] = {0, 0, 0};
  std::int8_t link_b[3] = {0, 0, 0};
};

struct ContactGeometry {
  bool touching = false;        // the bodies overlap (gap < 0)
  // the quick test: the unchanged cached normal separates the pair by gap_m > margin
  bool separated_by_cached_plane = false;
  double gap_m = 0.0;           // signed gap along normal (m); negative = overlap depth
  Vec3 normal = Vec3::UnitZ();  // unit, from A to B
  Vec3 point_m = Vec3::Zero();  // contact point (world, m): centre of the overlap region; valid if touching
  Vec3 plane_point_m = Vec3::Zero();  // a point of the common plane (mid-way between the supports)
  // centre of the contact area: A ∩ B projected on the common plane (world, m), valid if
  // touching. Unlike point_m (the depth-weighted centre) it does not run to the deeper
  // edge as the overlap vanishes: the place for forces that do not scale with depth (dashpot).
  Vec3 area_centre_m = Vec3::Zero();
  double overlap_volume_m3 = 0.0;  // volume of A ∩ B (m^3); valid if touching
  double contact_area_m2 = 0.0;    // its cross-section facing n (m^2) = d volume / d depth
  int iterations = 0;           // search effort, for diagnostics and benchmarks
};

struct SteadyFace;

// Finds the common plane of A and B. The cache is read as the warm start and
// overwritten with the new normal. Pairs whose gap along the cached normal
// exceeds margin_m are reported as disjoint without a full search (the plane
// still separates them); gap_m is then a lower bound of the true gap.
// steady (steady_face.h), if given: the pair's steady face, used in place of the
// face search where its budget allows and renewed by each complete search; the
// result is the same bits with or without it.
ContactGeometry find_common_plane(const PlacedConvex& a, const PlacedConvex& b, PlaneCache& cache,
                                  double margin_m, SteadyFace* steady = nullptr);

// support of a placed body: max over world vertices of x.n, with the vertex index
int support_vertex(std::span<const Vec3> world_vertices, const Vec3& n, double& height_m);

}  // namespace dem
