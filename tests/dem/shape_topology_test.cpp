#include "dem/shape_topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <set>
#include <utility>

#include "dem/convex_polyhedron.h"
#include "test_shapes.h"

namespace dem {
namespace {

// the position of directed edge (i -> j) in face f's winding, or -1
int winding_position(const std::vector<int>& face, int i, int j) {
  for (size_t k = 0; k < face.size(); ++k)
    if (face[k] == i && face[(k + 1) % face.size()] == j) return static_cast<int>(k);
  return -1;
}

void check_topology(const ConvexPolyhedron& s, const std::string& name) {
  const ShapeTopology& t = s.topology();
  const auto& faces = s.faces();
  ASSERT_EQ(t.face_vertex_mask.size(), faces.size()) << name;
  ASSERT_EQ(t.face_begin.size(), faces.size() + 1) << name;
  for (size_t f = 0; f < faces.size(); ++f) {
    std::uint64_t mask = 0;
    for (int i : faces[f]) mask |= std::uint64_t{1} << i;
    EXPECT_EQ(t.face_vertex_mask[f], mask) << name << " face " << f;
    const std::vector<int> flat(t.face_vertex.begin() + t.face_begin[f], t.face_vertex.begin() + t.face_begin[f + 1]);
    EXPECT_EQ(flat, faces[f]) << name << " face " << f;
  }
  // each face corner names the edge to the next corner
  ASSERT_EQ(t.face_edge.size(), t.face_vertex.size()) << name;
  for (size_t f = 0; f < faces.size(); ++f)
    for (size_t k = 0; k < faces[f].size(); ++k) {
      const int i = faces[f][k], j = faces[f][(k + 1) % faces[f].size()];
      const ShapeTopology::Edge& e = t.edges[static_cast<size_t>(t.face_edge[static_cast<size_t>(t.face_begin[f]) + k])];
      EXPECT_EQ(e.lo, std::min(i, j)) << name << " face " << f;
      EXPECT_EQ(e.hi, std::max(i, j)) << name << " face " << f;
    }
  // each vertex's ring: its neighbours, each once, consecutive ones w_k -> s -> w_k+1 along
  // the winding of one face
  ASSERT_EQ(t.vertex_ring_begin.size(), s.vertices().size() + 1) << name;
  for (size_t v = 0; v < s.vertices().size(); ++v) {
    const int begin = t.vertex_ring_begin[v], size = t.vertex_ring_begin[v + 1] - begin;
    std::uint64_t ring = 0;
    for (int k = 0; k < size; ++k) ring |= std::uint64_t{1} << t.vertex_ring[static_cast<size_t>(begin + k)];
    EXPECT_EQ(ring, t.vertex_neighbour_mask[v]) << name << " vertex " << v;
    EXPECT_EQ(size, std::popcount(t.vertex_neighbour_mask[v])) << name << " vertex " << v;
    for (int k = 0; k < size; ++k) {
      const int w0 = t.vertex_ring[static_cast<size_t>(begin + k)];
      const int w1 = t.vertex_ring[static_cast<size_t>(begin + (k + 1) % size)];
      bool found = false;
      for (const auto& face : faces)
        for (size_t q = 0; q < face.size(); ++q)
          found = found || (face[q] == w0 && face[(q + 1) % face.size()] == static_cast<int>(v) &&
                            face[(q + 2) % face.size()] == w1);
      EXPECT_TRUE(found) << name << " vertex " << v << ": no face runs " << w0 << " -> " << v << " -> " << w1;
    }
  }
  // every edge once, with its two faces: lo -> hi in one winding, hi -> lo in the other
  EXPECT_EQ(t.edges.size(), s.edges().size()) << name;
  std::set<std::pair<int, int>> seen;
  for (const ShapeTopology::Edge& e : t.edges) {
    EXPECT_LT(e.lo, e.hi) << name;
    EXPECT_TRUE(seen.insert({e.lo, e.hi}).second) << name << " edge " << e.lo << "-" << e.hi << " twice";
    ASSERT_GE(e.face_lo_hi, 0) << name;
    ASSERT_GE(e.face_hi_lo, 0) << name;
    EXPECT_GE(winding_position(faces[static_cast<size_t>(e.face_lo_hi)], e.lo, e.hi), 0) << name;
    EXPECT_GE(winding_position(faces[static_cast<size_t>(e.face_hi_lo)], e.hi, e.lo), 0) << name;
  }
  // order of first appearance: faces in index order, each along its winding
  std::vector<std::pair<int, int>> expected;
  for (const auto& face : faces)
    for (size_t k = 0; k < face.size(); ++k) {
      const int i = face[k], j = face[(k + 1) % face.size()];
      const std::pair<int, int> e{std::min(i, j), std::max(i, j)};
      if (std::find(expected.begin(), expected.end(), e) == expected.end()) expected.push_back(e);
    }
  ASSERT_EQ(expected.size(), t.edges.size()) << name;
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(t.edges[k].lo, expected[k].first) << name << " edge " << k;
    EXPECT_EQ(t.edges[k].hi, expected[k].second) << name << " edge " << k;
  }
}

TEST(ShapeTopology, PrototypesAndPlatesHaveConsistentAdjacency) {
  for (const ParticleShape& p : test::six_prototypes()) check_topology(p.shape, p.name);
  check_topology(test::box(Vec3(0.3, 0.2, 0.003)), "plate");
  // and after a mirroring transform, which reverses the windings
  const ConvexPolyhedron mirrored = test::six_prototypes()[2].shape.transformed(-Mat3::Identity(), Vec3(1, 2, 3), 1.0);
  check_topology(mirrored, "mirrored pyramid");
}

}  // namespace
}  // namespace dem
