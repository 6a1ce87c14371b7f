#include "dem/shape_topology.h"

#include <cstddef>
#include <unordered_map>

namespace dem {

ShapeTopology make_shape_topology(const std::vector<std::vector<int>>& faces, int vertex_count) {
  ShapeTopology t;
  t.face_begin.push_back(0);
  // slot[lo * n + hi]: index of edge (lo, hi) + 1, 0 if not met yet
  const long long n = vertex_count;
  std::unordered_map<long long, int> slot;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& face = faces[f];
    std::uint64_t mask = 0;
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int i = face[k], j = face[k + 1 == face.size() ? 0 : k + 1];
      if (i < 64) mask |= std::uint64_t{1} << i;
      t.face_vertex.push_back(i);
      const int lo = i < j ? i : j, hi = i < j ? j : i;
      int& s = slot[lo * n + hi];
      if (s == 0) {
        t.edges.push_back({lo, hi, -1, -1});
        s = static_cast<int>(t.edges.size());
      }
      t.face_edge.push_back(s - 1);
      ShapeTopology::Edge& e = t.edges[static_cast<std::size_t>(s - 1)];
      (i < j ? e.face_lo_hi : e.face_hi_lo) = static_cast<int>(f);
    }
    t.face_vertex_mask.push_back(mask);
    t.face_begin.push_back(static_cast<int>(t.face_vertex.size()));
  }
  t.vertex_neighbour_mask.assign(static_cast<std::size_t>(vertex_count), 0);
  for (const ShapeTopology::Edge& e : t.edges) {
    if (e.hi >= 64) continue;
    t.vertex_neighbour_mask[static_cast<std::size_t>(e.lo)] |= std::uint64_t{1} << e.hi;
    t.vertex_neighbour_mask[static_cast<std::size_t>(e.hi)] |= std::uint64_t{1} << e.lo;
  }
  // the rings: at s, each face gives the step prev -> next of its winding; the ring
  // follows next(face) = prev(the next face)
  std::vector<std::vector<std::pair<int, int>>> steps(static_cast<std::size_t>(vertex_count));
  for (const auto& face : faces)
    for (std::size_t k = 0; k < face.size(); ++k)
      steps[static_cast<std::size_t>(face[k])].push_back(
          {face[(k + face.size() - 1) % face.size()], face[(k + 1) % face.size()]});
  t.vertex_ring_begin.push_back(0);
  for (const auto& at : steps) {
    if (!at.empty()) {
      std::pair<int, int> step = at.front();
      for (std::size_t k = 0; k < at.size(); ++k) {
        t.vertex_ring.push_back(step.first);
        for (const auto& other : at)
          if (other.first == step.second) {
            step = other;
            break;
          }
      }
    }
    t.vertex_ring_begin.push_back(static_cast<int>(t.vertex_ring.size()));
  }
  return t;
}

}  // namespace dem
