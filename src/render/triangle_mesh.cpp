#include "render/triangle_mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>

namespace render {

namespace {

void add_triangle(TriangleMesh& mesh, const dem::Vec3& a, const dem::Vec3& b, const dem::Vec3& c) {
  const dem::Vec3 n = (b - a).cross(c - a);
  if (n.norm() < 1e-20) return;  // degenerate
  const Eigen::Vector3f nf = n.normalized().cast<float>();
  for (const dem::Vec3* p : {&a, &b, &c})
    mesh.vertices.push_back({{float(p->x()), float(p->y()), float(p->z())}, {nf.x(), nf.y(), nf.z()}});
}

void add_node(TriangleMesh& mesh, const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& part = *scene.mMeshes[node.mMeshes[m]];
    auto world = [&](unsigned index) {
      const aiVector3D v = transform * part.mVertices[index];
      return dem::Vec3(v.x, v.y, v.z);
    };
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not drawn
      add_triangle(mesh, world(face.mIndices[0]), world(face.mIndices[1]), world(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) add_node(mesh, scene, *node.mChildren[c], transform);
}

}  // namespace

TriangleMesh mesh_of_polyhedron(const dem::ConvexPolyhedron& shape) {
  TriangleMesh mesh;
  const auto& v = shape.vertices();
  for (const auto& face : shape.faces())
    for (std::size_t i = 1; i + 1 < face.size(); ++i) add_triangle(mesh, v[face[0]], v[face[i]], v[face[i + 1]]);
  for (const auto& e : shape.edges()) mesh.edges.push_back({v[e.a], v[e.b]});
  return mesh;
}

TriangleMesh mesh_of_box(const dem::Vec3& h) {
  TriangleMesh mesh;
  auto corner = [&](int i) {
    return dem::Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  };
  // faces as corner quads, counter-clockwise seen from outside
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    add_triangle(mesh, corner(q[0]), corner(q[1]), corner(q[2]));
    add_triangle(mesh, corner(q[0]), corner(q[2]), corner(q[3]));
  }
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) mesh.edges.push_back({corner(i), corner(i | bit)});
  return mesh;
}

TriangleMesh load_mesh_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw MeshFileError("mesh file " + path + " does not exist");
  Assimp::Importer importer;
  // no vertex joining and no smoothing: the renderer shades each triangle flat
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) throw MeshFileError("cannot read mesh " + path + ": " + importer.GetErrorString());
  TriangleMesh mesh;
  add_node(mesh, *scene, *scene->mRootNode, aiMatrix4x4());
  if (mesh.vertices.empty()) throw MeshFileError("mesh " + path + " has no triangles");
  return mesh;
}

}  // namespace render
