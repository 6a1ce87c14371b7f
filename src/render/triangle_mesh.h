// Flat-shaded triangle lists: every triangle carries its face normal, so polyhedra
// read as polyhedra. Built from a ConvexPolyhedron, a box, or a mesh file (assimp).
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/convex_polyhedron.h"

namespace render {

struct MeshVertex {
  float position[3];  // m (body frame)
  float normal[3];    // unit face normal
};

struct TriangleMesh {
  std::vector<MeshVertex> vertices;  // 3 per triangle
  std::vector<std::array<dem::Vec3, 2>> edges;  // feature edges for outlines (m)
};

struct MeshFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// fan-triangulates each (convex, planar) face
TriangleMesh mesh_of_polyhedron(const dem::ConvexPolyhedron& shape);

// axis-aligned box of the given half extents, centred at the origin
TriangleMesh mesh_of_box(const dem::Vec3& half_extents_m);

// every object of the file, triangulated, with face normals recomputed from the
// triangles (flat plates stay flat whatever normals the file stores); throws MeshFileError
TriangleMesh load_mesh_file(const std::string& path);

}  // namespace render
