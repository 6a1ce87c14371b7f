// Precomputed adjacency of a polyhedron's faces, edges and vertices, for the
// contact kernels: they ask "which faces touch these vertices" and "which two
// faces meet at this edge" for every touching pair at every step, and answering
// from the face lists each time (nested vectors, an edge table rebuilt by
// search) cost more than the geometry itself.
#pragma once

#include <cstdint>
#include <vector>

namespace dem {

struct ShapeTopology {
  struct Edge {
    int lo, hi;        // vertex indices, lo < hi
    int face_lo_hi;    // the face whose winding runs lo -> hi
    int face_hi_lo;    // the other face
  };
  // per face: bit i set if vertex i is on it (vertices 0..63; the contact
  // kernels accept at most 32 vertices)
  std::vector<std::uint64_t> face_vertex_mask;
  // per vertex: bit j set if an edge joins it to vertex j (vertices 0..63)
  std::vector<std::uint64_t> vertex_neighbour_mask;
  // the faces' vertex lists, flat: face f is face_vertex[face_begin[f] .. face_begin[f + 1])
  std::vector<int> face_begin, face_vertex;
  // parallel to face_vertex: the index in `edges` of the edge from that vertex to the
  // next one of its face
  std::vector<int> face_edge;
  // per vertex s, its neighbours in the order of the faces around s: vertex_ring
  // [vertex_ring_begin[s] .. vertex_ring_begin[s + 1]), w_0, w_1, ..., where the face
  // holding s, w_k and w_k+1 runs w_k -> s -> w_k+1 along its winding (the ring turns
  // clockwise seen from outside). A plane that cuts s off alone crosses the edges
  // (s, w_k) in this order counter-clockwise seen from the cut-off part's far side.
  std::vector<int> vertex_ring_begin, vertex_ring;
  // every edge once, in the order of first appearance when the faces are read in
  // index order and each along its winding (the order the searches met them in
  // before: ties between equal candidates go the same way)
  std::vector<Edge> edges;
};

ShapeTopology make_shape_topology(const std::vector<std::vector<int>>& faces, int vertex_count);

}  // namespace dem
