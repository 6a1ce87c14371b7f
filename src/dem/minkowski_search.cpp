#include "dem/minkowski_search.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <algorithm>

#include "dem/support.h"

namespace dem {
namespace {

constexpr int kMaxEdges = 96;  // a polyhedron of <= 32 vertices has <= 90 edges

// an edge seen on the Gauss map: the arc between its two face normals
struct Arc {
  Vec3 n1, n2;  // world face normals (reversed for B: the Gauss map of -B)
  Vec3 pole;    // n1 x n2, normal of the arc's great circle
  Vec3 dir_m;   // world edge vector
  Vec3 mid_m;   // the middle of the edge's piece within reach
  double half_m;  // half that piece's length
  int vertex;   // an end point
  int edge;     // the edge's index in the shape's topology
  int f1, f2;   // the faces of n1 and n2, as positions in the body's list of reaching faces
};

// the faces with a vertex in reach (index order); position[f] = place in that list
int reaching_faces(const ShapeTopology& t, std::uint64_t reach, int* out, int* position) {
  int count = 0;
  for (size_t f = 0; f < t.face_vertex_mask.size(); ++f) {
    if ((t.face_vertex_mask[f] & reach) == 0) continue;
    position[f] = count;
    out[count++] = static_cast<int>(f);
  }
  return count;
}

// the arc of edge k (sign -1: on the Gauss map of -B), without its piece in reach
void place_arc(const PlacedConvex& body, const WorldFaces& faces, double sign, int k, Arc& arc) {
  const ShapeTopology::Edge& e = body.shape->topology().edges[static_cast<size_t>(k)];
  arc.n1 = sign * faces.normal[e.face_lo_hi];  // the same bits as the lists of reaching normals
  arc.n2 = sign * faces.normal[e.face_hi_lo];
  arc.pole = arc.n1.cross(arc.n2);
  arc.vertex = e.lo;
  arc.edge = k;
  arc.dir_m = body.world_vertices[static_cast<size_t>(e.hi)] - body.world_vertices[static_cast<size_t>(e.lo)];
}

// arcs of the edges with an end point in reach, in the shape's fixed edge order.
// Both faces of such an edge hold that end point, so both are reaching faces.
// height[i]: vertex i's height along the search's direction; the piece within
// reach is the part at height >= level (A) or <= level (B, reversed).
int edge_arcs(const PlacedConvex& body, const WorldFaces& faces, bool reversed, std::uint64_t reach,
              const int* position, const double* height, double level_m, Arc* arcs) {
  const double sign = reversed ? -1.0 : 1.0;
  const auto v = body.world_vertices;
  const auto& edges = body.shape->topology().edges;
  const auto& lengths = body.shape->topology_edge_lengths_m();
  int count = 0;
  for (size_t k = 0; k < edges.size(); ++k) {
    const ShapeTopology::Edge& e = edges[k];
    if ((((reach >> e.lo) | (reach >> e.hi)) & 1) == 0) continue;
    if (e.face_lo_hi < 0 || e.face_hi_lo < 0) continue;  // not a closed surface: cannot happen
    if (count == kMaxEdges) throw std::length_error("minkowski search: more than 96 edges");
    Arc& arc = arcs[count++];
    place_arc(body, faces, sign, static_cast<int>(k), arc);
    arc.f1 = position[e.face_lo_hi];
    arc.f2 = position[e.face_hi_lo];
    // the piece within reach, [from, to] along the edge: all of it, or from the
    // end point in reach to the level (a bound only: its round-off does not matter)
    double from = 0.0, to = 1.0;
    const double s_lo = sign * (height[e.lo] - level_m), s_hi = sign * (height[e.hi] - level_m);
    if (s_lo < 0.0) from = s_lo / (s_lo - s_hi);
    if (s_hi < 0.0) to = s_lo / (s_lo - s_hi);
    arc.mid_m = v[e.lo] + (0.5 * (from + to)) * arc.dir_m;
    arc.half_m = 0.5 * (to - from) * body.scale * lengths[k];
  }
  return count;
}

// Which of the Gauss-map normals lie strictly (beyond kTol) on the positive and
// on the negative side of a great circle, as bit sets over the list. Crossings at
// or next to an end point are left out: there the direction is a face normal,
// which is a candidate of its own, and round-off would decide the signs
// (parallel faces and edges of aligned bodies).
constexpr double kTol = 1e-12;
struct Sides {
  std::uint64_t pos, neg;
};
Sides sides_of(const Vec3* gauss, int count, const Vec3& pole) {
  Sides s{0, 0};
  for (int r = 0; r < count; ++r) {
    const double d = gauss[r].dot(pole);
    s.pos |= std::uint64_t{d > kTol} << r;
    s.neg |= std::uint64_t{d < -kTol} << r;
  }
  return s;
}

// the end points of arc q lie on opposite sides of a great circle
bool straddles(const Sides& s, const Arc& q) {
  return (((s.pos >> q.f1) & (s.neg >> q.f2)) | ((s.neg >> q.f1) & (s.pos >> q.f2))) & 1;
}

// the point where arc p crosses arc q, if they cross (on the same side of the
// sphere), given that q straddles p's great circle (the same test as below)
bool arcs_cross(const Arc& p, const Arc& q, Vec3& at) {
  const double p1 = p.n1.dot(q.pole), p2 = p.n2.dot(q.pole);
  if (!((p1 > kTol && p2 < -kTol) || (p1 < -kTol && p2 > kTol))) return false;
  const double q1 = q.n1.dot(p.pole), q2 = q.n2.dot(p.pole);
  // the crossing of each arc with the other's great circle, as positive blends
  at = std::abs(p2) * p.n1 + std::abs(p1) * p.n2;
  const Vec3 other = std::abs(q2) * q.n1 + std::abs(q1) * q.n2;
  return at.dot(other) > 0.0;
}

// the face of B - A of two edges whose arcs cross (q straddling p's great
// circle): its outward normal and gap; false for (nearly) parallel edges, which
// have no reliable cross product (their face of B - A is then parallel to a face
// normal candidate)
bool edge_pair_face(const PlacedConvex& a, const PlacedConvex& b, const Arc& p, const Arc& q, Vec3& n, double& gap_m) {
  Vec3 at;
  if (!arcs_cross(p, q, at)) return false;
  n = p.dir_m.cross(q.dir_m);
  const double len = n.norm();
  if (!(len > 1e-9 * p.dir_m.norm() * q.dir_m.norm())) return false;
  n /= at.dot(n) < 0.0 ? -len : len;
  gap_m = n.dot(b.world_vertices[static_cast<size_t>(q.vertex)] - a.world_vertices[static_cast<size_t>(p.vertex)]);
  return true;
}

// the gap along a face normal n of A (offset: the face's plane), or along a
// reversed face normal n of B (offset: that face's plane along -n)
double gap_of_face_of_a(const PlacedConvex& b, const Vec3& n, double offset_m) {
  double h = 0.0;
  support_index(b.world_vertices, -n, h);
  return -h - offset_m;
}
double gap_of_face_of_b(const PlacedConvex& a, const Vec3& n, double offset_m) {
  double h = 0.0;
  support_index(a.world_vertices, n, h);
  return -offset_m - h;
}

using Kind = MinkowskiFace::Kind;

}  // namespace

AxisGap max_gap_over_minkowski_faces(const PlacedConvex& a, const PlacedConvex& b) {
  const WorldFaces fa(a), fb(b);
  return max_gap_over_minkowski_faces(a, fa, b, fb, Vec3::UnitZ(), -INFINITY, INFINITY, -INFINITY, false);
}

AxisGap max_gap_over_minkowski_faces(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b,
                                     const WorldFaces& fb, const Vec3& n_filter, double min_height_a_m,
                                     double max_height_b_m, double better_than_m, bool overlapping) {
  const auto va = a.world_vertices, vb = b.world_vertices;
  std::uint64_t reach_a = 0, reach_b = 0;
  int near_a[32], near_b[32];  // the vertices in reach
  int nna = 0, nnb = 0;
  double height_a[32], height_b[32];  // along n_filter
  for (int i = 0; i < static_cast<int>(va.size()); ++i) {
    height_a[i] = va[i].dot(n_filter);
    if (height_a[i] >= min_height_a_m) reach_a |= std::uint64_t{1} << i, near_a[nna++] = i;
  }
  for (int i = 0; i < static_cast<int>(vb.size()); ++i) {
    height_b[i] = vb[i].dot(n_filter);
    if (height_b[i] <= max_height_b_m) reach_b |= std::uint64_t{1} << i, near_b[nnb++] = i;
  }
  AxisGap best;
  best.gap_m = better_than_m;
  bool found = false;
  int faces_a[WorldFaces::kMax], faces_b[WorldFaces::kMax];
  int position_a[WorldFaces::kMax], position_b[WorldFaces::kMax];
  const int nfa = reaching_faces(a.shape->topology(), reach_a, faces_a, position_a);
  const int nfb = reaching_faces(b.shape->topology(), reach_b, faces_b, position_b);
  // the reaching faces' normals on the Gauss maps of A and of -B
  Vec3 gauss_a[WorldFaces::kMax], gauss_b[WorldFaces::kMax];
  for (int r = 0; r < nfa; ++r) gauss_a[r] = fa.normal[faces_a[r]];
  for (int r = 0; r < nfb; ++r) gauss_b[r] = -1.0 * fb.normal[faces_b[r]];  // the Gauss map of -B
  // face normals of A: A's top is that face, B's bottom its support. A face
  // that can beat the bar has its support among B's vertices in reach: the
  // lowest of those bounds the gap, the full support confirms it.
  for (int r = 0; r < nfa; ++r) {
    const Vec3& n = gauss_a[r];
    double low = INFINITY;
    for (int k = 0; k < nnb; ++k) low = std::min(low, vb[near_b[k]].dot(n));
    if (!(low - fa.offset_m[faces_a[r]] > best.gap_m)) continue;
    const double gap = gap_of_face_of_a(b, n, fa.offset_m[faces_a[r]]);
    if (gap > best.gap_m)
      best = {n, gap, {Kind::kFaceOfA, static_cast<std::int8_t>(faces_a[r]), -1}}, found = true;
  }
  for (int r = 0; r < nfb; ++r) {
    const Vec3& n = gauss_b[r];
    double high = -INFINITY;
    for (int k = 0; k < nna; ++k) high = std::max(high, va[near_a[k]].dot(n));
    if (!(-fb.offset_m[faces_b[r]] - high > best.gap_m)) continue;
    const double gap = gap_of_face_of_b(a, n, fb.offset_m[faces_b[r]]);
    if (gap > best.gap_m)
      best = {n, gap, {Kind::kFaceOfB, -1, static_cast<std::int8_t>(faces_b[r])}}, found = true;
  }
  // edge pairs that make a face of B - A: edge of A and edge of B are then the
  // supporting features along the cross product, so the gap needs no search.
  // The first side test only uses B's face normals, so it is done once per arc
  // of A against them, not once per pair.
  Arc arcs_a[kMaxEdges], arcs_b[kMaxEdges];
  auto edge_pairs = [&](int na, int nb) {
    for (int i = 0; i < na; ++i) {
      Sides b_about_a{0, 0};
      bool sides_known = false;
      for (int j = 0; j < nb; ++j) {
        if (overlapping && best.gap_m < 0.0) {
          // B - A holds the origin: its best face holds the foot of the origin's
          // perpendicular, a difference b - a of points of the two edges as long as
          // the depth, no longer than the best so far, and both points within reach
          // (1e-9 more: the pieces' own round-off)
          const double reach_m = (arcs_a[i].half_m + arcs_b[j].half_m - best.gap_m) * (1.0 + 1e-9);
          if ((arcs_a[i].mid_m - arcs_b[j].mid_m).squaredNorm() > reach_m * reach_m) continue;
        }
        if (!sides_known) {
          b_about_a = sides_of(gauss_b, nfb, arcs_a[i].pole);
          sides_known = true;
        }
        if (!straddles(b_about_a, arcs_b[j])) continue;
        Vec3 n;
        double gap = 0.0;
        if (!edge_pair_face(a, b, arcs_a[i], arcs_b[j], n, gap)) continue;
        if (gap > best.gap_m)
          best = {n, gap,
                  {Kind::kEdges, static_cast<std::int8_t>(arcs_a[i].edge), static_cast<std::int8_t>(arcs_b[j].edge)}},
          found = true;
      }
    }
  };
  if (overlapping && best.gap_m < 0.0) {
    // The same argument once per edge of B for all of A's edges at once: A lies
    // in its bounding ball (centre c, radius R), so an edge of B farther than
    // R + depth from c holds no point b with |b - a| <= depth for a in A (a
    // margin far above round-off keeps it so in floating point; the bar only
    // rises). Should the best gap turn positive, the pairs are gone through again
    // without this shortcut, as the caller may then need a separating face.
    const AxisGap before = best;
    const bool found_before = found;
    const Vec3& c = a.pose.position_m;
    const double far_m = (a.scale * a.shape->bounding_radius_m() - best.gap_m) * (1.0 + kEdgeReachMargin);
    const int all_b = edge_arcs(b, fb, true, reach_b, position_b, height_b, max_height_b_m, arcs_b);
    int nb = 0;
    for (int j = 0; j < all_b; ++j) {
      const Vec3& p0 = vb[static_cast<size_t>(arcs_b[j].vertex)];
      if (squared_distance_to_segment(c, p0, arcs_b[j].dir_m) > far_m * far_m) continue;
      if (nb != j) arcs_b[nb] = arcs_b[j];
      ++nb;
    }
    const int na = nb > 0 ? edge_arcs(a, fa, false, reach_a, position_a, height_a, min_height_a_m, arcs_a) : 0;
    edge_pairs(na, nb);
    if (nb < all_b && !(best.gap_m < 0.0)) {
      best = before;
      found = found_before;
      const int na_all = edge_arcs(a, fa, false, reach_a, position_a, height_a, min_height_a_m, arcs_a);
      const int nb_all =
          na_all > 0 ? edge_arcs(b, fb, true, reach_b, position_b, height_b, max_height_b_m, arcs_b) : 0;
      edge_pairs(na_all, nb_all);
    }
  } else {
    const int na = edge_arcs(a, fa, false, reach_a, position_a, height_a, min_height_a_m, arcs_a);
    edge_pairs(na, na > 0 ? edge_arcs(b, fb, true, reach_b, position_b, height_b, max_height_b_m, arcs_b) : 0);
  }
  if (!found) best.gap_m = -INFINITY;
  return best;
}

AxisGap gap_of_minkowski_face(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b,
                              const WorldFaces& fb, const MinkowskiFace& face) {
  AxisGap out;
  out.face = face;
  out.gap_m = -INFINITY;
  switch (face.kind) {
    case Kind::kFaceOfA:
      out.normal = fa.normal[face.a];
      out.gap_m = gap_of_face_of_a(b, out.normal, fa.offset_m[face.a]);
      break;
    case Kind::kFaceOfB:
      out.normal = -1.0 * fb.normal[face.b];
      out.gap_m = gap_of_face_of_b(a, out.normal, fb.offset_m[face.b]);
      break;
    case Kind::kEdges: {
      Arc p, q;
      place_arc(a, fa, 1.0, face.a, p);
      place_arc(b, fb, -1.0, face.b, q);
      // q straddles p's great circle, tested as sides_of does
      const double d1 = q.n1.dot(p.pole), d2 = q.n2.dot(p.pole);
      if (!((d1 > kTol && d2 < -kTol) || (d1 < -kTol && d2 > kTol))) break;
      double gap = 0.0;
      if (edge_pair_face(a, b, p, q, out.normal, gap)) out.gap_m = gap;
      break;
    }
    case Kind::kNone:
      break;
  }
  return out;
}

}  // namespace dem
