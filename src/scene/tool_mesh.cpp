#include "scene/tool_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "dem/common_plane.h"
#include "scene/input_error.h"

namespace scene {
namespace {

namespace fs = std::filesystem;
using dem::Vec3;

// joining is quadratic in the stored vertices, the hull in the distinct ones
constexpr std::size_t kMaxStoredPartVertices = 20000;
constexpr std::size_t kMaxPartVertices = 256;
constexpr std::size_t kMaxParts = 32;

// A part as read: joined vertices and triangles (indices into them).
struct RawPart {
  std::string name;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

std::string format_point(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g) m", p.x(), p.y(), p.z());
  return buf;
}

// assimp stores coordinates as float; the shortest decimal that reads back as the same
// float is what the file said (0.149, not 0.14900000393), so the parts keep their exact sizes
double as_written(float value) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  double out = 0.0;
  std::from_chars(buf, result.ptr, out);
  return out;
}

// vertices closer than join_m are one vertex: files often repeat a corner per face
int join_vertex(RawPart& part, const Vec3& p, double join_m) {
  for (size_t i = 0; i < part.vertices.size(); ++i)
    if ((part.vertices[i] - p).norm() <= join_m) return static_cast<int>(i);
  part.vertices.push_back(p);
  return static_cast<int>(part.vertices.size()) - 1;
}

// the vertices of one part as stored (each corner once per face), before joining
std::size_t stored_vertices(const aiScene& scene, const aiNode& node) {
  std::size_t n = 0;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) n += scene.mMeshes[node.mMeshes[k]]->mNumVertices;
  return n;
}

void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent, std::vector<RawPart>& parts) {
  const Eigen::Matrix4d world = parent * to_eigen(node.mTransformation);
  if (stored_vertices(scene, node) > kMaxStoredPartVertices)
    throw InputError("part '" + std::string(node.mName.C_Str()) + "' holds " +
                     std::to_string(stored_vertices(scene, node)) + " stored vertices; at most " +
                     std::to_string(kMaxStoredPartVertices) + " are read (split it into convex objects)");
  if (node.mNumMeshes > 0) {
    RawPart part;
    part.name = node.mName.length > 0 ? node.mName.C_Str() : scene.mMeshes[node.mMeshes[0]]->mName.C_Str();
    if (part.name.empty()) {
      part.name = "part ";
      part.name += std::to_string(parts.size());
    }
    // a tolerance relative to the part's size (1e-9 of it), found from the raw points first
    double extent_m = 0.0;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
      for (unsigned v = 0; v < mesh.mNumVertices; ++v)
        extent_m = std::max(extent_m, static_cast<double>(mesh.mVertices[v].Length()));
    }
    const double join_m = 1e-9 * std::max(extent_m, 1e-3);
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
      std::vector<int> index(mesh.mNumVertices);
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& a = mesh.mVertices[v];
        const Eigen::Vector4d p = world * Eigen::Vector4d(as_written(a.x), as_written(a.y), as_written(a.z), 1.0);
        index[v] = join_vertex(part, p.head<3>() / p.w(), join_m);
      }
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no surface
        part.triangles.push_back({index[face.mIndices[0]], index[face.mIndices[1]], index[face.mIndices[2]]});
      }
    }
    parts.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], world, parts);
}

// Signed volume enclosed by the triangles (positive when wound outwards).
double enclosed_volume_m3(const RawPart& part) {
  double volume = 0.0;
  for (const auto& t : part.triangles)
    volume += part.vertices[t[0]].dot(part.vertices[t[1]].cross(part.vertices[t[2]])) / 6.0;
  return volume;
}

// every vertex finite, and few enough for the hull's brute force
void check_part_vertices(const RawPart& part, const std::string& where) {
  for (const Vec3& v : part.vertices)
    if (!v.allFinite()) throw InputError(where + ": the vertex " + format_point(v) + " is not a finite number");
  if (part.vertices.size() > kMaxPartVertices)
    throw InputError(where + " has " + std::to_string(part.vertices.size()) + " distinct vertices; a part may have " +
                     std::to_string(kMaxPartVertices) + " (split it into convex objects of fewer vertices)");
}

dem::ConvexPolyhedron convex_part(const RawPart& part, const fs::path& file) {
  const std::string where = file.string() + ": part '" + part.name + "'";
  check_part_vertices(part, where);
  dem::ConvexPolyhedron hull;
  try {
    hull = dem::ConvexPolyhedron::hull(part.vertices);
  } catch (const dem::GeometryError& e) {
    throw InputError(where + " has no volume: " + e.what());
  }
  try {
    dem::check_vertex_limit(hull);
  } catch (const dem::GeometryError& e) {
    throw InputError(where + " has " + e.what() + " per part (split it into convex objects of fewer vertices)");
  }
  const double hull_volume_m3 = hull.mass_properties().volume_m3;
  double extent_m = 0.0;
  for (const Vec3& v : part.vertices)
    for (const Vec3& w : part.vertices) extent_m = std::max(extent_m, (v - w).norm());
  const double tol_m = 1e-6 * extent_m;
  // a convex part has every vertex on its hull's surface: one inside is a dent
  for (const Vec3& v : part.vertices) {
    double height_m = -std::numeric_limits<double>::infinity();
    for (size_t f = 0; f < hull.face_normals().size(); ++f)
      height_m = std::max(height_m, hull.face_normals()[f].dot(v) - hull.face_offsets()[f]);
    if (height_m < -tol_m) {
      char depth[32];
      std::snprintf(depth, sizeof depth, "%.3g", -height_m * 1e3);
      throw InputError(where + " is not convex: its vertex " + format_point(v) + " lies " + depth +
                       " mm inside its convex hull (split it into convex objects)");
    }
  }
  // a closed surface: every directed edge has its reverse in a neighbouring triangle
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : part.triangles)
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  for (const auto& [edge, count] : directed)
    if (count != 1 || directed.find({edge.second, edge.first}) == directed.end())
      throw InputError(where + " is not a closed surface: the edge from " + format_point(part.vertices[edge.first]) +
                       " to " + format_point(part.vertices[edge.second]) +
                       (count != 1 ? " is used twice in the same direction" : " borders one face only"));
  // and a closed surface enclosing exactly its hull is convex (a dent or fold encloses less)
  const double mesh_volume_m3 = enclosed_volume_m3(part);
  if (mesh_volume_m3 < 0.0) throw InputError(where + " has its faces wound inwards (negative enclosed volume)");
  if (std::abs(mesh_volume_m3 - hull_volume_m3) > 1e-6 * hull_volume_m3) {
    char numbers[128];
    std::snprintf(numbers, sizeof numbers, "it encloses %.6g m^3, its convex hull %.6g m^3", mesh_volume_m3,
                  hull_volume_m3);
    throw InputError(where + " is not convex: " + numbers + " (split it into convex objects)");
  }
  return hull;
}

}  // namespace

std::vector<ToolPart> load_tool_mesh(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": cannot open the mesh file (no such file)");
  Assimp::Importer importer;
  // keep node transforms (applied here) and one node per object; no merging of meshes
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(file.string() + ": cannot read the mesh: " + importer.GetErrorString());

  std::vector<RawPart> raw;
  try {
    collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), raw);
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  if (raw.empty()) throw InputError(file.string() + ": the file holds no meshes");
  if (raw.size() > kMaxParts)
    throw InputError(file.string() + ": " + std::to_string(raw.size()) + " parts; a tool may have " +
                     std::to_string(kMaxParts));

  std::vector<ToolPart> parts;
  std::set<std::string> names;
  for (const RawPart& part : raw) {
    if (!names.insert(part.name).second)
      throw InputError(file.string() + ": two parts are named '" + part.name + "': part names must be unique");
    parts.push_back({part.name, convex_part(part, file)});
  }
  return parts;
}

}  // namespace scene
