#include "dem/overlap_region.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "dem/convex_cut.h"

namespace dem {
namespace {

constexpr int kMaxPolygon = 32 + WorldFaces::kMax;  // each clipping plane adds at most one vertex

// running sums of the cones from an apex on the boundary of A ∩ B (all of
// non-negative volume, as A ∩ B is convex: no cancellation)
struct Moments {
  bool have_apex = false;
  Vec3 apex_m = Vec3::Zero();
  double volume6_m3 = 0.0;                // 6 x volume
  Vec3 moment_m4 = Vec3::Zero();         // sum of 6 x volume x (centroid - apex) x 4
  // the boundary facing +n (towards B) covers the contact area once when projected
  Vec3 up = Vec3::UnitZ();
  double area2_m2 = 0.0;         // 2 x projected area
  Vec3 area_moment_m3 = Vec3::Zero();  // sum of 2 x projected area x (centroid - apex) x 3
};

// clips the polygon p (n vertices, counter-clockwise from outside, d: their
// signed distances to the plane) to the side d <= 0; returns the new count
int clip(const Vec3* p, const double* d, int n, Vec3* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 == n ? 0 : i + 1;
    if (d[i] <= 0.0) out[m++] = p[i];
    if ((d[i] <= 0.0) != (d[j] <= 0.0)) out[m++] = p[i] + (d[i] / (d[i] - d[j])) * (p[j] - p[i]);
  }
  return m;
}

void add_fan(const Vec3* p, int n, Moments& mom) {
  if (!mom.have_apex) {
    mom.have_apex = true;
    mom.apex_m = p[0];
  }
  // fan of tetrahedra (apex, p0, pi, pi+1)
  const Vec3 q0 = p[0] - mom.apex_m;
  for (int i = 1; i + 1 < n; ++i) {
    const Vec3 q1 = p[i] - mom.apex_m, q2 = p[i + 1] - mom.apex_m;
    const double v6 = q0.dot(q1.cross(q2));
    mom.volume6_m3 += v6;
    mom.moment_m4 += v6 * (q0 + q1 + q2);
    const double up2 = (q1 - q0).cross(q2 - q0).dot(mom.up);
    if (up2 > 0.0) {
      mom.area2_m2 += up2;
      mom.area_moment_m3 += up2 * (q0 + q1 + q2);
    }
  }
}

// the faces of a body with a vertex inside the overlap slab: only those can
// bound A ∩ B, and only their planes can cut the other body's faces inside the
// slab (a slice of a convex body is bounded by the faces that cross it)
struct SlabFaces {
  int count = 0;
  int index[WorldFaces::kMax];
  std::uint64_t vertices = 0;  // the vertices in the slab (bit i: vertex i)
};

SlabFaces slab_faces(const PlacedConvex& x, const Vec3& dir, double level_m) {
  const auto v = x.world_vertices;
  std::uint64_t in = 0;
  for (size_t i = 0; i < v.size(); ++i) in |= std::uint64_t{v[i].dot(dir) >= level_m} << i;
  SlabFaces out;
  out.vertices = in;
  const auto& masks = x.shape->topology().face_vertex_mask;
  for (size_t f = 0; f < masks.size(); ++f)
    if ((masks[f] & in) != 0) out.index[out.count++] = static_cast<int>(f);
  return out;
}

// true if face f of x lies in the plane of one of the other's slab faces, with
// the same outward normal: that part of the boundary of A ∩ B is already
// counted with the other's face (the first body keeps such faces)
bool coincident(const WorldFaces& mine_planes, int f, const WorldFaces& other, const SlabFaces& theirs,
                double tol_m) {
  for (int k = 0; k < theirs.count; ++k) {
    const int g = theirs.index[k];
    if (mine_planes.normal[f].dot(other.normal[g]) > 1.0 - 1e-12 &&
        std::abs(mine_planes.offset_m[f] - other.offset_m[g]) <= tol_m)
      return true;
  }
  return false;
}

// adds the slab faces of x, clipped to the other body's slab planes, to the
// moments. Points within tol_m outside a plane count as inside, so that a face
// lying in a plane of the other body is not cut by round-off. mine_planes: x's
// own planes, given for the second body only (to skip coincident faces).
void add_clipped_faces(const PlacedConvex& x, const SlabFaces& mine, const WorldFaces* mine_planes,
                       const WorldFaces& other, const SlabFaces& theirs, double tol_m, Moments& mom) {
  const auto v = x.world_vertices;
  const ShapeTopology& topo = x.shape->topology();
  // signed distances of the vertices to the other's planes, shared by the
  // faces, and for each vertex the set of planes it is outside of (bit k)
  double dist[32][WorldFaces::kMax];
  std::uint64_t outside[32];
  bool known[32] = {};
  Vec3 buf[2][kMaxPolygon];
  double d[kMaxPolygon];
  for (int fi = 0; fi < mine.count; ++fi) {
    if (mine_planes != nullptr && coincident(*mine_planes, mine.index[fi], other, theirs, tol_m)) continue;
    const int* face = topo.face_vertex.data() + topo.face_begin[mine.index[fi]];
    const int face_size = topo.face_begin[mine.index[fi] + 1] - topo.face_begin[mine.index[fi]];
    std::uint64_t any_out = 0, all_out = ~std::uint64_t{0};
    for (int q = 0; q < face_size; ++q) {
      const int i = face[q];
      if (!known[i]) {
        known[i] = true;
        outside[i] = 0;
        for (int k = 0; k < theirs.count; ++k) {
          const int f = theirs.index[k];
          dist[i][k] = other.normal[f].dot(v[i]) - other.offset_m[f] - tol_m;
          outside[i] |= std::uint64_t{dist[i][k] > 0.0} << k;
        }
      }
      any_out |= outside[i];
      all_out &= outside[i];
    }
    // a plane with every vertex outside empties the face; planes with every
    // vertex inside leave it alone
    if (all_out != 0) continue;
    int n = face_size;
    for (int i = 0; i < n; ++i) buf[0][i] = v[face[i]];
    int cur = 0;
    bool first = true;
    for (std::uint64_t bits = any_out; bits != 0 && n >= 3; bits &= bits - 1) {
      const int k = std::countr_zero(bits);
      const int f = theirs.index[k];
      bool cut = false;
      for (int i = 0; i < n; ++i) {
        // the first cut sees the face's own vertices; later ones new vertices
        d[i] = first ? dist[face[i]][k] : other.normal[f].dot(buf[cur][i]) - other.offset_m[f] - tol_m;
        cut = cut || d[i] > 0.0;
      }
      first = false;
      if (!cut) continue;
      n = clip(buf[cur], d, n, buf[1 - cur]);
      cur = 1 - cur;
    }
    if (n >= 3) add_fan(buf[cur], n, mom);
  }
}

// Drops the slab faces of the second body whose plane has all of the first body,
// grown by the tolerance, strictly on its inner side: such a face cannot meet
// A (its clipped polygon is empty) and its plane cuts no face of A (no vertex
// of A is outside it), so dropping them changes no bit of the result. They are
// the side faces of a plate under a particle, which otherwise get clipped
// against every face of the particle. The grown body: with rho the smallest
// distance of A's face planes from its centre c, A grown by tol lies within
// (1 + tol / rho) A about c, inside the sphere of radius r (1 + tol / rho);
// the extra 1e-6 r keeps round-off far away.
// (scale * min offset is the smallest of scale * offset, to the bit: scale > 0)
void drop_far_faces(SlabFaces& faces, const WorldFaces& planes, const PlacedConvex& other, double tol_m) {
  const double rho = other.scale * other.shape->min_face_offset_m();
  if (!(rho > 0.0)) return;  // centre not inside: no bound
  const double r = other.scale * other.shape->bounding_radius_m();
  const double reach = r * (1.0 + tol_m / rho) + 1e-6 * r;
  const Vec3& c = other.pose.position_m;
  int kept = 0;
  for (int k = 0; k < faces.count; ++k) {
    const int g = faces.index[k];
    if (planes.normal[g].dot(c) - planes.offset_m[g] < -reach) continue;
    faces.index[kept++] = g;
  }
  faces.count = kept;
}

// The cap of add_cap when S is one vertex s: the pyramid from s over the base through
// the crossings of the edges at s, taken in the order of the faces around s (the
// vertex's ring, shape_topology.h). With s as the apex of the cone sums the sides add
// no volume (s lies in their planes), only their area facing +n; the base adds the rest.
// d: the signed distances to the cutting plane ys.index[cut] of s and its neighbours.
// Same conditions as add_cap; the sums of the same solid, in another order.
bool add_vertex_cap(const PlacedConvex& x, std::uint64_t in_slab, const WorldFaces& y, const SlabFaces& ys, int cut,
                    const double* d, double tol_m, Moments& mom) {
  const auto p = x.world_vertices;
  const ShapeTopology& topo = x.shape->topology();
  const int s = std::countr_zero(in_slab);
  const int* ring = topo.vertex_ring.data() + topo.vertex_ring_begin[static_cast<size_t>(s)];
  const int m = topo.vertex_ring_begin[static_cast<size_t>(s) + 1] - topo.vertex_ring_begin[static_cast<size_t>(s)];
  constexpr int kMaxRing = 32;
  if (m < 3 || m > kMaxRing) return false;
  Vec3 u[kMaxRing];  // crossing - s
  for (int k = 0; k < m; ++k) {
    const int w = ring[k];
    u[k] = (d[s] / (d[s] - d[w])) * (p[w] - p[s]);
    const Vec3 at = p[s] + u[k];
    for (int q = 0; q < ys.count; ++q)
      if (q != cut && !(y.normal[ys.index[q]].dot(at) - y.offset_m[ys.index[q]] < -tol_m)) return false;
  }
  mom.have_apex = true;
  mom.apex_m = p[s];
  // the sides (u_k, s, u_k+1): no volume from the apex in their plane
  for (int k = 0; k < m; ++k) {
    const Vec3& a = u[k];
    const Vec3& b = u[k + 1 == m ? 0 : k + 1];
    const double up2 = b.cross(a).dot(mom.up);
    if (up2 > 0.0) {
      mom.area2_m2 += up2;
      mom.area_moment_m3 += up2 * (a + b);
    }
  }
  // the base u_0, u_1, ..., counter-clockwise seen from below it
  for (int k = 1; k + 1 < m; ++k) {
    const double v6 = u[0].dot(u[k].cross(u[k + 1]));
    mom.volume6_m3 += v6;
    mom.moment_m4 += v6 * (u[0] + u[k] + u[k + 1]);
    const double up2 = (u[k] - u[0]).cross(u[k + 1] - u[0]).dot(mom.up);
    if (up2 > 0.0) {
      mom.area2_m2 += up2;
      mom.area_moment_m3 += up2 * (u[0] + u[k] + u[k + 1]);
    }
  }
  return true;
}

// The neighbours of s in the order of its ring (shape_topology.h), starting after
// `after` (itself left out: one fewer than s's degree); returns their count
int ring_after(const ShapeTopology& topo, int s, int after, int* out) {
  const int* ring = topo.vertex_ring.data() + topo.vertex_ring_begin[static_cast<size_t>(s)];
  const int m = topo.vertex_ring_begin[static_cast<size_t>(s) + 1] - topo.vertex_ring_begin[static_cast<size_t>(s)];
  int at = 0;
  while (at < m && ring[at] != after) ++at;
  for (int k = 1; k < m; ++k) out[k - 1] = ring[(at + k) % m];
  return m - 1;
}

// The cap of add_cap when S is an edge s1 s2 (s1 < s2), with s1 as the apex of the cone
// sums: the faces at s1 (those around it and the two along the edge) add no volume,
// only their area facing +n; the faces around s2 alone and the base add the rest. The
// base runs through the crossings of the edges at s1, in the order of s1's ring from
// s2 on, then those at s2, in the order of s2's ring from s1 on (each face at S closes
// its polygon with a base edge, walked the other way by the base). Same conditions and
// arguments as add_vertex_cap.
bool add_edge_cap(const PlacedConvex& x, std::uint64_t in_slab, const WorldFaces& y, const SlabFaces& ys, int cut,
                  const double* d, double tol_m, Moments& mom) {
  const auto p = x.world_vertices;
  const ShapeTopology& topo = x.shape->topology();
  const int s1 = std::countr_zero(in_slab), s2 = std::countr_zero(in_slab & (in_slab - 1));
  constexpr int kMaxRing = 32;
  int r1[kMaxRing], r2[kMaxRing];
  const int m1 = ring_after(topo, s1, s2, r1), m2 = ring_after(topo, s2, s1, r2);
  if (m1 < 2 || m2 < 2) return false;
  auto inside_others = [&](const Vec3& at) {
    for (int q = 0; q < ys.count; ++q)
      if (q != cut && !(y.normal[ys.index[q]].dot(at) - y.offset_m[ys.index[q]] < -tol_m)) return false;
    return true;
  };
  // the crossings, relative to s1
  const Vec3 e = p[s2] - p[s1];
  Vec3 base[2 * kMaxRing];
  for (int k = 0; k < m1; ++k) {
    const int w = r1[k];
    base[k] = (d[s1] / (d[s1] - d[w])) * (p[w] - p[s1]);
    if (!inside_others(p[s1] + base[k])) return false;
  }
  for (int k = 0; k < m2; ++k) {
    const int w = r2[k];
    const Vec3 along = (d[s2] / (d[s2] - d[w])) * (p[w] - p[s2]);
    if (!inside_others(p[s2] + along)) return false;
    base[m1 + k] = e + along;
  }
  const Vec3* u1 = base;
  const Vec3* u2 = base + m1;
  const int m = m1 + m2;
  mom.have_apex = true;
  mom.apex_m = p[s1];
  // triangles a, b, c (counter-clockwise seen from outside, relative to s1)
  auto add_area = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double up2 = (b - a).cross(c - a).dot(mom.up);
    if (up2 > 0.0) {
      mom.area2_m2 += up2;
      mom.area_moment_m3 += up2 * (a + b + c);
    }
  };
  auto add_cone = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double v6 = a.dot(b.cross(c));
    mom.volume6_m3 += v6;
    mom.moment_m4 += v6 * (a + b + c);
    add_area(a, b, c);
  };
  const Vec3 o = Vec3::Zero();  // s1
  for (int k = 0; k + 1 < m1; ++k) add_area(u1[k], o, u1[k + 1]);   // around s1: X1_k -> s1 -> X1_k+1
  for (int k = 0; k + 1 < m2; ++k) add_cone(u2[k], e, u2[k + 1]);   // around s2: X2_k -> s2 -> X2_k+1
  add_area(u1[m1 - 1], o, e);  // along the edge: X1_last -> s1 -> s2 -> X2_0
  add_area(u1[m1 - 1], e, u2[0]);
  add_area(u2[m2 - 1], e, o);  // and X2_last -> s2 -> s1 -> X1_0
  add_area(u2[m2 - 1], o, u1[0]);
  for (int k = 1; k + 1 < m; ++k) add_cone(base[0], base[k], base[k + 1]);
  return true;
}

// The common cases of a vertex, an edge or a face of one body pressed through a
// face of the other, without clipping polygons against each other. Let S be
// the vertices of body x in the slab. If every vertex of S is strictly inside
// every slab plane of the other body y, and every neighbour of S (a vertex
// outside S joined to it by an edge) is strictly outside one of those planes,
// f, then S is exactly the set of x's vertices inside f (the vertices of a
// convex body on one side of a plane are connected by its edges, and the
// neighbours of S are all outside), so x cut by f is the cap spanned by S and
// the points where the edges leaving S cross f. If those points are strictly
// inside y's other slab planes too, the cap lies in y (y within the slab is the
// slab cut by its slab planes), hence x ∩ y is the cap. Its boundary: x's faces
// that hold a vertex of S, each cut by f alone, and the base in f through the
// crossing points. These are the polygons the clipping would produce, fed to
// the same cone sums; only the round-off differs, and the clipping tolerance,
// which there lets points within tol_m outside a plane count as inside (a
// change of the volume of order tol_m times the cap's surface).
// Returns false, leaving mom alone, if the configuration is not that.
bool add_cap(const PlacedConvex& x, std::uint64_t in_slab, const WorldFaces& y, const SlabFaces& ys, double tol_m,
             Moments& mom) {
  const auto p = x.world_vertices;
  const ShapeTopology& topo = x.shape->topology();
  for (std::uint64_t bits = in_slab; bits != 0; bits &= bits - 1) {
    const Vec3& q = p[std::countr_zero(bits)];
    for (int k = 0; k < ys.count; ++k)
      if (!(y.normal[ys.index[k]].dot(q) - y.offset_m[ys.index[k]] < -tol_m)) return false;
  }
  std::uint64_t neighbours = 0;
  for (std::uint64_t bits = in_slab; bits != 0; bits &= bits - 1)
    neighbours |= topo.vertex_neighbour_mask[static_cast<size_t>(std::countr_zero(bits))];
  neighbours &= ~in_slab;
  if (neighbours == 0) return false;
  // the cutting plane: the only slab plane of y with every neighbour strictly outside
  int cut = -1;
  for (int k = 0; k < ys.count && cut != -2; ++k) {
    const int g = ys.index[k];
    bool all_out = true;
    for (std::uint64_t bits = neighbours; bits != 0 && all_out; bits &= bits - 1)
      all_out = y.normal[g].dot(p[std::countr_zero(bits)]) - y.offset_m[g] > tol_m;
    if (all_out) cut = cut == -1 ? k : -2;
  }
  if (cut < 0) return false;
  const int gc = ys.index[cut];
  double d[32];  // signed distances to the cutting plane of S and its neighbours
  for (std::uint64_t bits = in_slab | neighbours; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    d[i] = y.normal[gc].dot(p[i]) - y.offset_m[gc];
  }
  if (!mom.have_apex) {
    if ((in_slab & (in_slab - 1)) == 0) return add_vertex_cap(x, in_slab, y, ys, cut, d, tol_m, mom);
    const int s = std::countr_zero(in_slab);
    if (std::popcount(in_slab) == 2 && (topo.vertex_neighbour_mask[static_cast<size_t>(s)] & in_slab) != 0)
      return add_edge_cap(x, in_slab, y, ys, cut, d, tol_m, mom);
  }
  // where the edges leaving S (s in S, w outside) cross f, each computed and checked once
  constexpr int kMaxEdges = 96;  // 3 V - 6 for V <= 32 vertices
  constexpr int kMaxCut = 32;
  if (topo.edges.size() > kMaxEdges) return false;
  Vec3 at[kMaxEdges];
  int crossed = 0;
  for (size_t e = 0; e < topo.edges.size(); ++e) {
    const ShapeTopology::Edge& edge = topo.edges[e];
    const bool lo_in = (in_slab >> edge.lo) & 1, hi_in = (in_slab >> edge.hi) & 1;
    if (lo_in == hi_in) continue;
    const int s = lo_in ? edge.lo : edge.hi, w = lo_in ? edge.hi : edge.lo;
    at[e] = p[s] + (d[s] / (d[s] - d[w])) * (p[w] - p[s]);
    for (int k = 0; k < ys.count; ++k)
      if (k != cut && !(y.normal[ys.index[k]].dot(at[e]) - y.offset_m[ys.index[k]] < -tol_m)) return false;
    if (++crossed > kMaxCut) return false;
  }
  // x's faces at S, cut by f. Each enters S once and leaves once (or lies in S):
  // the base edge of face F runs from its leaving crossing back to its entering
  // one, so the base visits the entering crossings with F's successor the face
  // that enters S over the edge F leaves by.
  int leave_edge[WorldFaces::kMax];  // per face at S: the edge it leaves S by
  int first_enter = -1;              // the edge the first face (by index) enters S by
  Moments cap = mom;
  Vec3 polygon[kMaxPolygon];
  for (size_t f = 0; f < topo.face_vertex_mask.size(); ++f) {
    if ((topo.face_vertex_mask[f] & in_slab) == 0) continue;
    const int* face = topo.face_vertex.data() + topo.face_begin[f];
    const int* face_edge = topo.face_edge.data() + topo.face_begin[f];
    const int size = topo.face_begin[f + 1] - topo.face_begin[f];
    int m = 0, enters = 0, leaves = 0;
    leave_edge[f] = -1;
    for (int q = 0; q < size; ++q) {
      const int i = face[q], j = face[q + 1 == size ? 0 : q + 1];
      const bool i_in = (in_slab >> i) & 1, j_in = (in_slab >> j) & 1;
      if (i_in) polygon[m++] = p[i];
      if (i_in == j_in) continue;
      polygon[m++] = at[face_edge[q]];
      if (i_in) {
        leave_edge[f] = face_edge[q], ++leaves;
      } else {
        if (first_enter < 0) first_enter = face_edge[q];
        ++enters;
      }
    }
    if (enters != leaves || enters > 1) return false;  // not a convex face: cannot happen
    add_fan(polygon, m, cap);
  }
  if (crossed < 3 || first_enter < 0) return false;
  Vec3 base[kMaxCut];
  for (int n = 0, e = first_enter; n < crossed; ++n) {
    base[n] = at[e];
    // the next: where the face entering S over e leaves it (face_lo_hi runs lo -> hi)
    const ShapeTopology::Edge& edge = topo.edges[static_cast<size_t>(e)];
    e = leave_edge[((in_slab >> edge.lo) & 1) != 0 ? edge.face_hi_lo : edge.face_lo_hi];
    // one ring through every cut face, back at the first one last: anything else cannot happen
    if (e < 0 || (e == first_enter) != (n + 1 == crossed)) return false;
  }
  add_fan(base, crossed, cap);
  mom = cap;
  return true;
}

// the edge of a body whose two end points are exactly the vertices in the slab
const ShapeTopology::Edge* slab_edge(const PlacedConvex& x, std::uint64_t in_slab) {
  if (std::popcount(in_slab) != 2) return nullptr;
  for (const ShapeTopology::Edge& e : x.shape->topology().edges)
    if (((std::uint64_t{1} << e.lo) | (std::uint64_t{1} << e.hi)) == in_slab) return &e;
  return nullptr;
}

// An edge of A pressed across an edge of B, the other common case (a third of
// the touching pairs of a settled bed). Let T be the intersection of the four
// half-spaces of the faces that meet at the two edges: A ∩ B lies in T, and if
// T is a tetrahedron whose four vertices lie strictly (by more than tol_m) inside
// every other face plane of A and of B, T lies in A and in B (both convex), so
// A ∩ B = T. Its vertices: the line of A's edge cut by B's two planes and the line
// of B's edge cut by A's two. Returns false, leaving mom alone, otherwise (mom must be
// empty: the sums start at a vertex of T).
bool add_wedges(const PlacedConvex& a, std::uint64_t slab_a, const WorldFaces& pa, const PlacedConvex& b,
                std::uint64_t slab_b, const WorldFaces& pb, double tol_m, Moments& mom) {
  if (mom.have_apex) return false;  // the sums below start from empty ones
  const ShapeTopology::Edge* ea = slab_edge(a, slab_a);
  if (ea == nullptr) return false;
  const ShapeTopology::Edge* eb = slab_edge(b, slab_b);
  if (eb == nullptr) return false;
  const Vec3 n[4] = {pa.normal[ea->face_lo_hi], pa.normal[ea->face_hi_lo], pb.normal[eb->face_lo_hi],
                     pb.normal[eb->face_hi_lo]};
  const double o[4] = {pa.offset_m[ea->face_lo_hi], pa.offset_m[ea->face_hi_lo], pb.offset_m[eb->face_lo_hi],
                       pb.offset_m[eb->face_hi_lo]};
  // vertex k of T lies on the three planes other than plane k
  Vec3 v[4];
  for (int k = 0; k < 4; ++k) {
    const int i = k == 0 ? 1 : 0, j = k <= 1 ? 2 : 1, l = k <= 2 ? 3 : 2;
    const Vec3 jl = n[j].cross(n[l]);
    const double det = n[i].dot(jl);
    // planes (nearly) through one line (parallel faces): no tetrahedron to trust
    if (!(std::abs(det) > 1e-9)) return false;
    v[k] = (o[i] * jl + o[j] * n[l].cross(n[i]) + o[l] * n[i].cross(n[j])) / det;
    if (!(n[k].dot(v[k]) - o[k] < -tol_m)) return false;
  }
  auto inside_others = [&](const WorldFaces& planes, int skip1, int skip2) {
    for (int f = 0; f < planes.count; ++f) {
      if (f == skip1 || f == skip2) continue;
      for (const Vec3& q : v)
        if (!(planes.normal[f].dot(q) - planes.offset_m[f] < -tol_m)) return false;
    }
    return true;
  };
  if (!inside_others(pa, ea->face_lo_hi, ea->face_hi_lo) || !inside_others(pb, eb->face_lo_hi, eb->face_hi_lo))
    return false;
  // T's sums directly, with its vertex 0 as the apex: the cone over its face 0 is T
  // itself, the other faces hold the apex; the area facing +n from the faces whose
  // outward normal (n[k]) says so
  mom.have_apex = true;
  mom.apex_m = v[0];
  const Vec3 q[4] = {Vec3::Zero(), v[1] - v[0], v[2] - v[0], v[3] - v[0]};
  const double v6 = std::abs(q[1].dot(q[2].cross(q[3])));
  mom.volume6_m3 += v6;
  mom.moment_m4 += v6 * (q[1] + q[2] + q[3]);
  for (int k = 0; k < 4; ++k) {
    if (!(n[k].dot(mom.up) > 0.0)) continue;
    const Vec3& t0 = q[k == 0 ? 1 : 0];
    const Vec3& t1 = q[k <= 1 ? 2 : 1];
    const Vec3& t2 = q[k <= 2 ? 3 : 2];
    const double up2 = std::abs((t1 - t0).cross(t2 - t0).dot(mom.up));
    mom.area2_m2 += up2;
    mom.area_moment_m3 += up2 * (t0 + t1 + t2);
  }
  return true;
}

// A ∩ B as A cut by B's slab planes, widened by tol_m like the clipping's (the slab
// planes of B and the slab bound A ∩ B, and B's slab planes imply the slab's lower
// side: the faces at B's lowest vertex are among them). B's plane that faces A most
// squarely goes first: it leaves the cap of A that the others trim, so they cut few
// faces. Returns false, leaving mom alone, if the cut gave up (convex_cut.h).
bool add_cut(const PlacedConvex& a, const WorldFaces& pb, const SlabFaces& sb, const Vec3& n, double tol_m,
             Moments& mom) {
  if (sb.count == 0) return false;
  int first = 0;
  for (int k = 1; k < sb.count; ++k)
    if (pb.normal[sb.index[k]].dot(n) < pb.normal[sb.index[first]].dot(n)) first = k;
  ConvexCut body(a);
  for (int k = -1; k < sb.count; ++k) {
    if (k == first) continue;
    const int g = sb.index[k < 0 ? first : k];
    const ConvexCut::Result r = body.cut(pb.normal[g], pb.offset_m[g] + tol_m);
    if (r == ConvexCut::Result::kEmpty) return true;  // no volume
    if (r != ConvexCut::Result::kCut) return false;
  }
  Vec3 polygon[ConvexCut::kMaxFaceSize];
  for (int f = 0; f < body.face_slots(); ++f) {
    const int size = body.face_size(f);
    for (int q = 0; q < size; ++q) polygon[q] = body.face_vertex(f, q);
    if (size >= 3) add_fan(polygon, size, mom);
  }
  return true;
}

}  // namespace

// The closed forms (cap, wedges) are exact but round differently from the clipping
// (last bits); the engine uses them, the tests compare them with the clipping.
constexpr bool kClosedForms = true;

bool overlap_integrals(const PlacedConvex& a, const WorldFaces& pa, const PlacedConvex& b, const WorldFaces& pb,
                       const Vec3& n, double top_a_m, double bottom_b_m, double tol_m, OverlapIntegrals& out) {
  return overlap_integrals(a, pa, b, pb, n, top_a_m, bottom_b_m, tol_m, kClosedForms, out);
}

bool overlap_integrals(const PlacedConvex& a, const WorldFaces& pa, const PlacedConvex& b, const WorldFaces& pb,
                       const Vec3& n, double top_a_m, double bottom_b_m, double tol_m, bool allow_cap,
                       OverlapIntegrals& out) {
  const SlabFaces sa = slab_faces(a, n, bottom_b_m - tol_m);
  SlabFaces sb = slab_faces(b, -n, -top_a_m - tol_m);
  drop_far_faces(sb, pb, a, tol_m);
  Moments mom;
  mom.up = n;
  // one body's few vertices in the slab pressed through a face of the other, or
  // two edges pressed across each other, need no clipping
  out.method = OverlapMethod::clipping;
  if (allow_cap) {
    if (add_cap(a, sa.vertices, pb, sb, tol_m, mom) || add_cap(b, sb.vertices, pa, sa, tol_m, mom))
      out.method = OverlapMethod::cap;
    else if (add_wedges(a, sa.vertices, pa, b, sb.vertices, pb, tol_m, mom))
      out.method = OverlapMethod::wedges;
  }
  if (allow_cap && out.method == OverlapMethod::clipping && add_cut(a, pb, sb, n, tol_m, mom))
    out.method = OverlapMethod::cut;
  if (out.method == OverlapMethod::clipping) {
    add_clipped_faces(a, sa, nullptr, pb, sb, tol_m, mom);
    add_clipped_faces(b, sb, &pb, pa, sa, tol_m, mom);
  }
  if (!(mom.volume6_m3 > 0.0)) return false;
  out.volume_m3 = mom.volume6_m3 / 6.0;
  // tetrahedron centroid = apex + (a0 + a1 + a2) / 4
  out.centroid_m = mom.apex_m + mom.moment_m4 / (4.0 * mom.volume6_m3);
  out.contact_area_m2 = 0.5 * mom.area2_m2;
  // triangle centroid = apex + (q0 + q1 + q2) / 3
  out.area_centre_m = mom.area2_m2 > 0.0 ? mom.apex_m + mom.area_moment_m3 / (3.0 * mom.area2_m2) : out.centroid_m;
  return true;
}

}  // namespace dem
