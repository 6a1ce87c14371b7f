// A closed convex polyhedron: vertices, planar faces with outward normals and
// counter-clockwise winding (seen from outside), unique edges.
//
// Everything solid in bucketdem is one of these: particles (in their principal
// frame, unit volume), bin plates, the gate and the bucket's parts.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/shape_topology.h"
#include "dem/types.h"

namespace dem {

// a point set or face list that is no valid convex polyhedron
struct GeometryError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// the most points hull() takes: its brute force grows with the fourth power of their number
inline constexpr std::size_t kMaxHullPoints = 1024;

// Integrals of a solid of unit density.
struct MassProperties {
  double volume_m3 = 0.0;
  Vec3 centroid_m = Vec3::Zero();
  Mat3 inertia_per_density_m5 = Mat3::Zero();  // about the centroid; multiply by density (kg/m^3)
};

class ConvexPolyhedron {
 public:
  struct Edge {
    int a, b;
  };

  ConvexPolyhedron() = default;

  // Takes explicit faces (vertex indices, counter-clockwise seen from outside) and
  // validates them: planar, closed, consistently wound, outward, convex.
  // Throws GeometryError naming the offending face or edge.
  ConvexPolyhedron(std::vector<Vec3> vertices, std::vector<std::vector<int>> faces);

  // The convex hull of a point cloud (interior and duplicate points dropped).
  // Throws GeometryError if a point is not finite, the points are coplanar, fewer than
  // four or more than kMaxHullPoints.
  static ConvexPolyhedron hull(std::span<const Vec3> points);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<std::vector<int>>& faces() const { return faces_; }
  const std::vector<Vec3>& face_normals() const { return normals_; }
  // plane of face f: normal.dot(x) == offset (m)
  const std::vector<double>& face_offsets() const { return offsets_; }
  const std::vector<Edge>& edges() const { return edges_; }
  // face/edge/vertex adjacency for the contact kernels
  const ShapeTopology& topology() const { return topology_; }
  // the length of topology().edges[k] (m)
  const std::vector<double>& topology_edge_lengths_m() const { return topology_edge_lengths_m_; }
  // radius of the smallest origin-centred sphere holding every vertex (m)
  double bounding_radius_m() const { return bounding_radius_m_; }
  // radius of a ball inside: about the vertices' mean, the nearest face plane (m)
  double inner_radius_m() const { return inner_radius_m_; }
  // the smallest face offset: the distance from the origin to the nearest face
  // plane (m), <= 0 if the origin is not inside
  double min_face_offset_m() const { return min_face_offset_m_; }

  MassProperties mass_properties() const;

  // x -> scale * (rotation * x) + translation
  ConvexPolyhedron transformed(const Mat3& rotation, const Vec3& translation_m, double scale) const;

  // true if p lies inside or on the surface, within tol_m
  bool contains(const Vec3& p, double tol_m = 0.0) const;

 private:
  void build_derived();

  std::vector<Vec3> vertices_;
  std::vector<std::vector<int>> faces_;
  std::vector<Vec3> normals_;
  std::vector<double> offsets_;
  std::vector<Edge> edges_;
  ShapeTopology topology_;
  std::vector<double> topology_edge_lengths_m_;
  double bounding_radius_m_ = 0.0;
  double inner_radius_m_ = 0.0;
  double min_face_offset_m_ = 0.0;
};

// A shape moved to its principal frame: centroid at the origin, principal axes
// along x, y, z with ascending moments, and scaled to unit volume.
struct PrincipalShape {
  ConvexPolyhedron shape;            // unit volume (m^3), principal frame
  Vec3 inertia_per_density_m5;       // principal moments of the unit-volume shape
  Mat3 rotation_from_input;          // principal frame = rotation * (input - centroid) / scale
  double scale_from_input = 1.0;
};

PrincipalShape to_principal_frame(const ConvexPolyhedron& input);

}  // namespace dem
