#include "dem/common_plane.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "dem/gjk.h"
#include "dem/minkowski_search.h"
#include "dem/overlap_region.h"
#include "dem/steady_face.h"
#include "dem/support.h"

namespace dem {
namespace {

constexpr int kMaxOuterIterations = 32;

// gap(n) = min_B x.n - max_A x.n with the supporting vertices and heights
struct GapEval {
  double gap_m;
  double top_a_m;     // max over A of x.n
  double bottom_b_m;  // min over B of x.n
  int ia, ib;
};

GapEval gap_along(const PlacedConvex& a, const PlacedConvex& b, const Vec3& n) {
  GapEval g;
  double hb = 0.0;
  g.ia = support_index(a.world_vertices, n, g.top_a_m);
  g.ib = support_index(b.world_vertices, -n, hb);
  g.bottom_b_m = -hb;
  g.gap_m = g.bottom_b_m - g.top_a_m;
  return g;
}

struct Plane {
  Vec3 normal;
  double gap_m;
  bool exact_link = false;  // found by a converged GJK on the real bodies (disjoint)
  Vec3 link_mid_m = Vec3::Zero();
  // |x| of a boundary point x of B - A met on the way (infinite if none)
  double boundary_radius_m = INFINITY;
  // the supports along normal, when already evaluated (saves the scans later)
  bool have_eval = false;
  GapEval eval{};
};

// a plane whose supports are known
Plane plane_of(const Vec3& n, const GapEval& g) {
  Plane p{n, g.gap_m};
  p.have_eval = true;
  p.eval = g;
  return p;
}

// gap_along(a, b, p.normal), evaluated at most once per normal
const GapEval& eval_of(const PlacedConvex& a, const PlacedConvex& b, Plane& p) {
  if (!p.have_eval) {
    p.eval = gap_along(a, b, p.normal);
    p.have_eval = true;
  }
  return p.eval;
}

// Shortest link method from a start normal. While the gap along n is
// negative, B is virtually moved along n by -gap + eps so that the bodies are
// disjoint; GJK's shortest link of that pair is the next n. Each step cannot
// lower the gap (gap'(m) = gap(m) + t n.m is maximised at the new m and
// n.m <= 1), and at a fixed point the gap is stationary on the sphere: a local
// maximum. Once the gap is positive, one plain GJK gives the exact distance.
Plane shortest_link(const PlacedConvex& a, const PlacedConvex& b, const Vec3& n, const GapEval& start,
                    double length_m, GjkSimplex& simplex, int& iterations) {
  const auto va = a.world_vertices, vb = b.world_vertices;
  // separation of the virtually moved pair: small enough for long steps, large
  // enough for a well-conditioned direction of the link
  const double eps_m = 1e-3 * length_m;
  Plane p = plane_of(n, start);
  for (int k = 0; k < kMaxOuterIterations; ++k) {
    ++iterations;
    if (p.gap_m > 0.0) {
      const GjkResult r = gjk_distance(va, vb, Vec3::Zero(), p.normal, length_m, simplex);
      iterations += r.iterations;
      if (!r.intersecting && r.distance_m > 0.0) {
        p.normal = r.closest_m / r.distance_m;
        p.gap_m = r.distance_m;
        p.exact_link = true;
        p.have_eval = false;
        p.link_mid_m = 0.5 * (r.witness_a_m + r.witness_b_m);
      }
      return p;  // intersecting here can only be round-off at a gap ~ 0: keep p
    }
    const double t_m = -p.gap_m + eps_m;
    const GjkResult r = gjk_distance(va, vb, t_m * p.normal, p.normal, length_m, simplex);
    iterations += r.iterations;
    if (r.intersecting || !(r.distance_m > 0.0)) break;
    // the closest point of the moved pair, moved back, lies on the boundary of B - A
    p.boundary_radius_m = std::min(p.boundary_radius_m, (r.closest_m - t_m * p.normal).norm());
    const Vec3 m = r.closest_m / r.distance_m;
    const GapEval gm = gap_along(a, b, m);
    if (!(gm.gap_m > p.gap_m + 1e-15 * length_m)) break;  // fixed point (to round-off)
    p.normal = m;
    p.gap_m = gm.gap_m;
    p.eval = gm;
  }
  return p;
}

// A full search for a pair without history. Disjoint pairs: GJK is exact
// and global. Overlapping pairs: the complete Minkowski-face search.
Plane cold_search(const PlacedConvex& a, const PlacedConvex& b, double length_m, GjkSimplex& simplex,
                  int& iterations) {
  Vec3 n = b.pose.position_m - a.pose.position_m;
  n = n.squaredNorm() > 0.0 ? n.normalized() : Vec3::UnitZ();
  {
    const GjkResult r = gjk_distance(a.world_vertices, b.world_vertices, Vec3::Zero(), n, length_m, simplex);
    iterations += r.iterations;
    if (!r.intersecting && r.distance_m > 0.0) {
      Plane p{r.closest_m / r.distance_m, r.distance_m, true, 0.5 * (r.witness_a_m + r.witness_b_m)};
      return p;
    }
  }
  // overlapping: the gap has local maxima, search every face of B - A
  const AxisGap m = max_gap_over_minkowski_faces(a, b);
  simplex = GjkSimplex{};
  return plane_of(m.normal, gap_along(a, b, m.normal));
}

// The climb stops at a local maximum of the gap, and the contact may have moved
// on to another face of B - A since the last step. Any face nearer to the
// origin than the boundary point met by the climb is made of features near the
// overlap slab: search those. If one separates, the pair is disjoint after all.
void complete_locally(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b, const WorldFaces& fb,
                      double length_m, Plane& p, GjkSimplex& simplex, int& iterations) {
  const GapEval g = eval_of(a, b, p);
  const double r_m = p.boundary_radius_m;
  // a better face by round-off only: keep the climb's plane and its simplex
  const AxisGap m = max_gap_over_minkowski_faces(a, fa, b, fb, p.normal, g.bottom_b_m - r_m, g.top_a_m + r_m,
                                                 p.gap_m + 1e-12 * length_m, false);
  ++iterations;
  if (!(m.gap_m > p.gap_m + 1e-12 * length_m)) return;
  // the gap along the new normal, from the supports (the search's value assumes its features)
  const GapEval gm = gap_along(a, b, m.normal);
  if (!(gm.gap_m > p.gap_m)) return;
  if (gm.gap_m > 0.0) {
    p = shortest_link(a, b, m.normal, gm, length_m, simplex, iterations);
  } else {
    p = plane_of(m.normal, gm);
    simplex = GjkSimplex{};
  }
}

// The search of a pair still overlapping along its cached normal n, without
// the climb. The gap along n is -d < 0, so B - A lies in the half-space
// x.(-n) <= d; if B - A holds the origin, the ray from it along -n leaves
// B - A within d: a boundary point x with |x| <= d, which is all the Minkowski
// face search needs (R = d) to find the global maximum of the gap. Whether the
// origin is inside is decided by what the search finds: a face with a positive
// gap separates the pair (then GJK measures the link from it), and a non-empty
// overlap volume along the best face proves the overlap. Neither (an empty
// overlap along a negative face: the pair may have separated, or touch at round-off):
// returns false, and the caller climbs as before.
// A steady face whose budget is not spent stands in for the face search: it is
// then the search's result (steady_face.h) as long as its gap is negative and
// passes the bar (with a partner: the better of the two, clear of the other by
// eps). Each complete search that proves the overlap renews it, and so does a
// step where it stood in, when the caller asks (steady_face_request).
bool direct_search(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b, const WorldFaces& fb,
                   const GapEval& g, const Vec3& n, double length_m, Plane& p,
                   std::optional<OverlapIntegrals>& overlap, int& iterations, SteadyFace* steady) {
  const double d_m = -g.gap_m;
  ++iterations;
  // the gap along n bounds the maximum from below: faces under it need no support scan
  const double bar_m = g.gap_m - 1e-12 * length_m;
  const double eps_m = 1e-9 * length_m;  // the steady face's lead over every other face
  AxisGap m;
  bool searched = true;
  if (steady != nullptr && steady->usable) {
    m = gap_of_minkowski_face(a, fa, b, fb, steady->face);
    bool tie = false;
    if (steady->partner.kind != MinkowskiFace::Kind::kNone) {
      // a pair of faces: the better one is the search's answer, unless they are within
      // eps of each other (then only the search knows which of the two it returns)
      const AxisGap other = gap_of_minkowski_face(a, fa, b, fb, steady->partner);
      tie = !(std::abs(other.gap_m - m.gap_m) > eps_m);
      if (other.gap_m > m.gap_m) {
        steady->partner = m.face;
        m = other;
      }
    }
    searched = tie || !(m.gap_m < -eps_m && m.gap_m > bar_m);
  }
  if (searched) m = max_gap_over_minkowski_faces(a, fa, b, fb, n, g.bottom_b_m - d_m, g.top_a_m + d_m, bar_m, true);
  if (!(m.gap_m > -INFINITY)) return false;
  // the same normal to the bit (a face of a body that has not turned): the same supports
  const GapEval gm = std::memcmp(m.normal.data(), n.data(), sizeof(Vec3)) == 0 ? g : gap_along(a, b, m.normal);
  if (gm.gap_m > 0.0) {
    GjkSimplex simplex;
    p = shortest_link(a, b, m.normal, gm, length_m, simplex, iterations);
    return p.exact_link;
  }
  OverlapIntegrals o;
  if (!overlap_integrals(a, fa, b, fb, m.normal, gm.top_a_m, gm.bottom_b_m, 1e-9 * length_m, o)) return false;
  p = plane_of(m.normal, gm);
  overlap = o;
  if (steady != nullptr) {
    steady->outcome = searched ? SteadyFace::Outcome::kRenewed : SteadyFace::Outcome::kUsed;
    steady->face = m.face;
    // a face that stood in is the best face here too: its bound holds from this pose
    if ((searched && steady->budget_after_search) || steady->want_budget)
      steady->budget_m =
          steady_face_budget_m(a, fa, b, fb, m.face, m.normal, gm.gap_m, gm.ia, gm.ib, eps_m, &steady->partner);
  }
  return true;
}

void check(const PlacedConvex& body) {
  if (body.shape == nullptr) throw std::invalid_argument("find_common_plane: body without shape");
  if (body.world_vertices.size() != body.shape->vertices().size())
    throw std::invalid_argument("find_common_plane: world_vertices do not match the shape");
  if (body.world_vertices.size() > kMaxShapeVertices)
    throw std::length_error("find_common_plane: shapes are limited to " + std::to_string(kMaxShapeVertices) + " vertices");
}

}  // namespace

void check_vertex_limit(const ConvexPolyhedron& shape) {
  if (shape.vertices().size() > kMaxShapeVertices)
    throw GeometryError(std::to_string(shape.vertices().size()) + " vertices; contact detection handles at most " +
                        std::to_string(kMaxShapeVertices));
}

namespace {

GjkSimplex cached_link(const PlaneCache& cache, const PlacedConvex& a, const PlacedConvex& b) {
  GjkSimplex s;
  const int na = static_cast<int>(a.world_vertices.size()), nb = static_cast<int>(b.world_vertices.size());
  for (int k = 0; k < cache.link_size && k < 3; ++k) {
    if (cache.link_a[k] < 0 || cache.link_a[k] >= na || cache.link_b[k] < 0 || cache.link_b[k] >= nb)
      return GjkSimplex{};  // a cache from other shapes: ignore it
    s.ia[k] = cache.link_a[k];
    s.ib[k] = cache.link_b[k];
    s.size = k + 1;
  }
  return s;
}

void store_link(const GjkSimplex& s, PlaneCache& cache) {
  // a 4-point simplex only remains when the origin was inside: nothing to keep
  cache.link_size = static_cast<std::int8_t>(s.size <= 3 ? s.size : 0);
  for (int k = 0; k < cache.link_size; ++k) {
    cache.link_a[k] = static_cast<std::int8_t>(s.ia[k]);
    cache.link_b[k] = static_cast<std::int8_t>(s.ib[k]);
  }
}

// everything past the quick test: search, contact point, cache update.
// Kept out of line so that the quick test stays small.
[[gnu::noinline]] ContactGeometry full_query(const PlacedConvex& a, const PlacedConvex& b, PlaneCache& cache,
                                             const GapEval* cached_gap, SteadyFace* steady) {
  ContactGeometry out;
  // the smaller body sets the scale of the round-off thresholds
  const double length_m =
      std::min(a.scale * a.shape->bounding_radius_m(), b.scale * b.shape->bounding_radius_m());
  Plane p;
  // world face planes: views of the caller's (computed here only where it keeps none).
  // Not std::optional: GCC 12 clears an optional's 2 KB of storage on every query.
  const WorldFaces fa(a), fb(b);
  std::optional<OverlapIntegrals> overlap;
  if (cached_gap != nullptr) {
    const GapEval& g = *cached_gap;
    bool direct = false;
    if (g.gap_m < 0.0) {
      direct = direct_search(a, fa, b, fb, g, cache.normal, length_m, p, overlap, out.iterations, steady);
    }
    if (direct) {
      store_link(GjkSimplex{}, cache);
    } else {
      GjkSimplex simplex = cached_link(cache, a, b);
      p = shortest_link(a, b, cache.normal, g, length_m, simplex, out.iterations);
      if (!p.exact_link) {
        complete_locally(a, fa, b, fb, length_m, p, simplex, out.iterations);
      }
      store_link(simplex, cache);
    }
  } else {
    GjkSimplex simplex;
    p = cold_search(a, b, length_m, simplex, out.iterations);
    store_link(simplex, cache);
  }
  out.normal = p.normal;
  out.gap_m = p.gap_m;
  out.touching = p.gap_m < 0.0;
  cache.normal = p.normal;
  cache.valid = true;
  if (out.touching) {
    const GapEval& g = eval_of(a, b, p);
    if (!overlap) {
      overlap.emplace();
      if (!overlap_integrals(a, fa, b, fb, p.normal, g.top_a_m, g.bottom_b_m, 1e-9 * length_m, *overlap)) {
        // no volume to round-off: the middle of the supporting features
        overlap->centroid_m = overlap->area_centre_m = 0.5 * (a.world_vertices[g.ia] + b.world_vertices[g.ib]);
      }
    }
    const Vec3& c = overlap->centroid_m;
    const Vec3& area = overlap->area_centre_m;
    out.overlap_volume_m3 = overlap->volume_m3;
    out.contact_area_m2 = overlap->contact_area_m2;
    out.point_m = c;
    // the common plane lies half-way between the two supporting planes
    const double mid_m = 0.5 * (g.top_a_m + g.bottom_b_m);
    out.plane_point_m = c + (mid_m - c.dot(p.normal)) * p.normal;
    out.area_centre_m = area + (mid_m - area.dot(p.normal)) * p.normal;
  } else if (p.exact_link) {
    out.plane_point_m = p.link_mid_m;  // (GJK's link: no support scan needed)
  } else {
    const GapEval& g = eval_of(a, b, p);
    out.plane_point_m = 0.5 * (a.world_vertices[g.ia] + b.world_vertices[g.ib]);
  }
  return out;
}

}  // namespace

ContactGeometry find_common_plane(const PlacedConvex& a, const PlacedConvex& b, PlaneCache& cache,
                                  double margin_m, SteadyFace* steady) {
  check(a);
  check(b);
  if (steady != nullptr) steady->outcome = SteadyFace::Outcome::kDropped;
  if (!cache.valid) return full_query(a, b, cache, nullptr, steady);
  const GapEval g = gap_along(a, b, cache.normal);
  if (!(g.gap_m > margin_m)) return full_query(a, b, cache, &g, steady);
  // the old plane still separates the pair by more than the margin
  ContactGeometry out;
  out.separated_by_cached_plane = true;
  out.gap_m = g.gap_m;
  out.normal = cache.normal;
  out.plane_point_m = 0.5 * (a.world_vertices[g.ia] + b.world_vertices[g.ib]);
  return out;
}

int support_vertex(std::span<const Vec3> world_vertices, const Vec3& n, double& height_m) {
  return support_index(world_vertices, n, height_m);
}

}  // namespace dem
