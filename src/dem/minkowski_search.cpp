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
  int vertex;   // an end point
};

// the faces with a vertex in reach
int reaching_faces(const ConvexPolyhedron& s, const bool* reach, int* out) {
  int count = 0;
  const auto& faces = s.faces();
  for (size_t f = 0; f < faces.size(); ++f) {
    for (int i : faces[f]) {
      if (reach[i]) {
        out[count++] = static_cast<int>(f);
        break;
      }
    }
  }
  return count;
}

// arcs of the edges with an end point in reach. Both faces of such an edge
// hold that end point, so the reaching faces list them all.
int edge_arcs(const PlacedConvex& body, const WorldFaces& faces, bool reversed, const bool* reach,
              const int* reaching, int nreaching, Arc* arcs) {
  struct Slot {
    int lo, hi;
    int face[2];
    int next;  // next slot with the same lo
  };
  Slot slots[kMaxEdges];
  int first[32];  // first slot of each lo vertex
  for (size_t i = 0; i < body.world_vertices.size(); ++i) first[i] = -1;
  int ns = 0;
  for (int r = 0; r < nreaching; ++r) {
    const auto& face = body.shape->faces()[reaching[r]];
    for (size_t k = 0; k < face.size(); ++k) {
      const int i = face[k], j = face[k + 1 == face.size() ? 0 : k + 1];
      if (!reach[i] && !reach[j]) continue;
      const int lo = i < j ? i : j, hi = i < j ? j : i;
      int at = first[lo];
      while (at >= 0 && slots[at].hi != hi) at = slots[at].next;
      if (at < 0) {
        if (ns == kMaxEdges) throw std::length_error("minkowski search: more than 96 edges");
        slots[ns] = {lo, hi, {-1, -1}, first[lo]};
        first[lo] = at = ns++;
      }
      // an edge runs lo -> hi in one of its faces and hi -> lo in the other
      slots[at].face[i < j ? 0 : 1] = reaching[r];
    }
  }
  const double sign = reversed ? -1.0 : 1.0;
  const auto v = body.world_vertices;
  int count = 0;
  for (int k = 0; k < ns; ++k) {
    if (slots[k].face[0] < 0 || slots[k].face[1] < 0) continue;  // not a closed surface: cannot happen
    Arc& arc = arcs[count++];
    arc.n1 = sign * faces.normal[slots[k].face[0]];
    arc.n2 = sign * faces.normal[slots[k].face[1]];
    arc.pole = arc.n1.cross(arc.n2);
    arc.vertex = slots[k].lo;
    arc.dir_m = v[slots[k].hi] - v[slots[k].lo];
  }
  return count;
}

// the point where arc p crosses arc q, if they cross (on the same side of the
// sphere). Crossings at or next to an end point are left out: there the
// direction is a face normal, which is a candidate of its own, and round-off
// would decide the signs (parallel faces and edges of aligned bodies).
bool arcs_cross(const Arc& p, const Arc& q, Vec3& at) {
  constexpr double kTol = 1e-12;
  const double q1 = q.n1.dot(p.pole), q2 = q.n2.dot(p.pole);
  if (!((q1 > kTol && q2 < -kTol) || (q1 < -kTol && q2 > kTol))) return false;
  const double p1 = p.n1.dot(q.pole), p2 = p.n2.dot(q.pole);
  if (!((p1 > kTol && p2 < -kTol) || (p1 < -kTol && p2 > kTol))) return false;
  // the crossing of each arc with the other's great circle, as positive blends
  at = std::abs(p2) * p.n1 + std::abs(p1) * p.n2;
  const Vec3 other = std::abs(q2) * q.n1 + std::abs(q1) * q.n2;
  return at.dot(other) > 0.0;
}

}  // namespace

AxisGap max_gap_over_minkowski_faces(const PlacedConvex& a, const PlacedConvex& b) {
  const WorldFaces fa(a), fb(b);
  return max_gap_over_minkowski_faces(a, fa, b, fb, Vec3::UnitZ(), -INFINITY, INFINITY, -INFINITY);
}

AxisGap max_gap_over_minkowski_faces(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b,
                                     const WorldFaces& fb, const Vec3& n_filter, double min_height_a_m,
                                     double max_height_b_m, double better_than_m) {
  const auto va = a.world_vertices, vb = b.world_vertices;
  bool reach_a[32], reach_b[32];
  int near_a[32], near_b[32];  // the vertices in reach
  int nna = 0, nnb = 0;
  for (int i = 0; i < static_cast<int>(va.size()); ++i)
    if ((reach_a[i] = va[i].dot(n_filter) >= min_height_a_m)) near_a[nna++] = i;
  for (int i = 0; i < static_cast<int>(vb.size()); ++i)
    if ((reach_b[i] = vb[i].dot(n_filter) <= max_height_b_m)) near_b[nnb++] = i;
  AxisGap best;
  best.gap_m = better_than_m;
  bool found = false;
  double h = 0.0;
  int faces_a[WorldFaces::kMax], faces_b[WorldFaces::kMax];
  const int nfa = reaching_faces(*a.shape, reach_a, faces_a);
  const int nfb = reaching_faces(*b.shape, reach_b, faces_b);
  // face normals of A: A's top is that face, B's bottom its support. A face
  // that can beat the bar has its support among B's vertices in reach: the
  // lowest of those bounds the gap, the full support confirms it.
  for (int r = 0; r < nfa; ++r) {
    const Vec3& n = fa.normal[faces_a[r]];
    double low = INFINITY;
    for (int k = 0; k < nnb; ++k) low = std::min(low, vb[near_b[k]].dot(n));
    if (!(low - fa.offset_m[faces_a[r]] > best.gap_m)) continue;
    support_index(vb, -n, h);
    const double gap = -h - fa.offset_m[faces_a[r]];
    if (gap > best.gap_m) best = {n, gap}, found = true;
  }
  for (int r = 0; r < nfb; ++r) {
    const Vec3 n = -fb.normal[faces_b[r]];
    double high = -INFINITY;
    for (int k = 0; k < nna; ++k) high = std::max(high, va[near_a[k]].dot(n));
    if (!(-fb.offset_m[faces_b[r]] - high > best.gap_m)) continue;
    support_index(va, n, h);
    const double gap = -fb.offset_m[faces_b[r]] - h;
    if (gap > best.gap_m) best = {n, gap}, found = true;
  }
  // edge pairs that make a face of B - A: edge of A and edge of B are then the
  // supporting features along the cross product, so the gap needs no search
  Arc arcs_a[kMaxEdges], arcs_b[kMaxEdges];
  const int na = edge_arcs(a, fa, false, reach_a, faces_a, nfa, arcs_a);
  const int nb = na > 0 ? edge_arcs(b, fb, true, reach_b, faces_b, nfb, arcs_b) : 0;
  for (int i = 0; i < na; ++i) {
    for (int j = 0; j < nb; ++j) {
      Vec3 at;
      if (!arcs_cross(arcs_a[i], arcs_b[j], at)) continue;
      Vec3 n = arcs_a[i].dir_m.cross(arcs_b[j].dir_m);
      const double len = n.norm();
      // (nearly) parallel edges have no reliable cross product; their face of
      // B - A is then parallel to a face normal candidate
      if (!(len > 1e-9 * arcs_a[i].dir_m.norm() * arcs_b[j].dir_m.norm())) continue;
      n /= at.dot(n) < 0.0 ? -len : len;
      const double gap = n.dot(vb[arcs_b[j].vertex] - va[arcs_a[i].vertex]);
      if (gap > best.gap_m) best = {n, gap}, found = true;
    }
  }
  if (!found) best.gap_m = -INFINITY;
  return best;
}

}  // namespace dem
