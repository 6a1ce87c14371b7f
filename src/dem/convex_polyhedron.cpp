#include "dem/convex_polyhedron.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace dem {
namespace {

double extent_of(std::span<const Vec3> points) {
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

// Newell's method: robust normal of a (nearly) planar polygon, length = 2 * area.
Vec3 newell_normal(const std::vector<Vec3>& v, const std::vector<int>& face) {
  Vec3 n = Vec3::Zero();
  for (size_t i = 0; i < face.size(); ++i) {
    const Vec3& p = v[face[i]];
    const Vec3& q = v[face[(i + 1) % face.size()]];
    n += p.cross(q);
  }
  return n;
}

}  // namespace

ConvexPolyhedron::ConvexPolyhedron(std::vector<Vec3> vertices, std::vector<std::vector<int>> faces)
    : vertices_(std::move(vertices)), faces_(std::move(faces)) {
  if (vertices_.size() < 4) throw GeometryError("a polyhedron needs at least 4 vertices");
  if (faces_.size() < 4) throw GeometryError("a polyhedron needs at least 4 faces");
  const double tol = 1e-9 * std::max(extent_of(vertices_), 1e-300);
  const int nv = static_cast<int>(vertices_.size());

  // closed and consistently wound: every directed edge once, its reverse once
  std::map<std::pair<int, int>, int> directed;
  for (size_t f = 0; f < faces_.size(); ++f) {
    const auto& face = faces_[f];
    if (face.size() < 3) throw GeometryError("face " + std::to_string(f) + " has fewer than 3 vertices");
    for (size_t i = 0; i < face.size(); ++i) {
      const int a = face[i], b = face[(i + 1) % face.size()];
      if (a < 0 || a >= nv) throw GeometryError("face " + std::to_string(f) + " refers to a missing vertex");
      if (++directed[{a, b}] > 1)
        throw GeometryError("edge " + std::to_string(a) + "-" + std::to_string(b) +
                            " is used twice in the same direction (inconsistent winding), face " +
                            std::to_string(f));
    }
  }
  for (const auto& [e, count] : directed) {
    if (!directed.contains({e.second, e.first}))
      throw GeometryError("edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                          " belongs to one face only: the surface is not closed");
  }
  build_derived();
  for (size_t f = 0; f < faces_.size(); ++f) {
    for (int i : faces_[f]) {
      if (std::abs(normals_[f].dot(vertices_[i]) - offsets_[f]) > 1e3 * tol)
        throw GeometryError("face " + std::to_string(f) + " is not planar");
    }
    for (int i = 0; i < nv; ++i) {
      if (normals_[f].dot(vertices_[i]) - offsets_[f] > 1e3 * tol)
        throw GeometryError("vertex " + std::to_string(i) + " lies outside the plane of face " +
                            std::to_string(f) + ": the polyhedron is not convex (or a face is wound inwards)");
    }
  }
  if (mass_properties().volume_m3 <= 0.0) throw GeometryError("faces are wound inwards (negative volume)");
}

namespace {

void check_hull_points(std::span<const Vec3> points) {
  if (points.size() < 4) throw GeometryError("a hull needs at least 4 points");
  if (points.size() > kMaxHullPoints)
    throw GeometryError(std::to_string(points.size()) + " points; a hull takes at most " +
                        std::to_string(kMaxHullPoints));
  for (size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) throw GeometryError("point " + std::to_string(i) + " is not finite");
}

}  // namespace

ConvexPolyhedron ConvexPolyhedron::hull(std::span<const Vec3> points) {
  check_hull_points(points);
  const double tol = 1e-9 * extent_of(points);
  const int n = static_cast<int>(points.size());

  // brute force over point triples: fine for the few dozen points of a particle or a plate
  struct Plane {
    Vec3 normal;
    double offset;
  };
  std::vector<Plane> planes;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Vec3 nrm = (points[j] - points[i]).cross(points[k] - points[i]);
        const double len = nrm.norm();
        if (len <= tol * tol * 1e6 || len <= 1e-12 * (points[j] - points[i]).squaredNorm()) continue;
        nrm /= len;
        bool above = false, below = false;
        for (int m = 0; m < n && !(above && below); ++m) {
          const double d = nrm.dot(points[m] - points[i]);
          if (d > tol) above = true;
          if (d < -tol) below = true;
        }
        if (above && below) continue;
        if (above) nrm = -nrm;
        const double off = nrm.dot(points[i]);
        const bool known = std::any_of(planes.begin(), planes.end(), [&](const Plane& p) {
          return p.normal.dot(nrm) > 1.0 - 1e-9 && std::abs(p.offset - off) <= 10 * tol;
        });
        if (!known) planes.push_back({nrm, off});
        // n points bound at most 2n - 4 faces; many more planes mean that the tolerance
        // cannot tell the points apart (scales 1e-300 and 1e+300 together), and the
        // search over them would run for hours
        if (planes.size() > 8 * points.size())
          throw GeometryError("the points are numerically degenerate: their scales differ too much for a hull");
      }
  if (planes.size() < 4 || !(tol > 0.0)) throw GeometryError("the points are coplanar: no volume");

  // hull vertices: distinct points lying on at least three face planes
  std::vector<Vec3> verts;
  for (int m = 0; m < n; ++m) {
    int on = 0;
    for (const Plane& p : planes)
      if (std::abs(p.normal.dot(points[m]) - p.offset) <= 10 * tol) ++on;
    if (on < 3) continue;
    const bool dup = std::any_of(verts.begin(), verts.end(),
                                 [&](const Vec3& v) { return (v - points[m]).norm() <= 10 * tol; });
    if (!dup) verts.push_back(points[m]);
  }

  // each face: its vertices sorted counter-clockwise about the outward normal
  std::vector<std::vector<int>> faces;
  for (const Plane& p : planes) {
    std::vector<int> face;
    Vec3 c = Vec3::Zero();
    for (int v = 0; v < static_cast<int>(verts.size()); ++v)
      if (std::abs(p.normal.dot(verts[v]) - p.offset) <= 10 * tol) {
        face.push_back(v);
        c += verts[v];
      }
    if (face.size() < 3) throw GeometryError("the points are too close together to span a face");
    c /= static_cast<double>(face.size());
    const Vec3 u = (verts[face[0]] - c).normalized();
    const Vec3 w = p.normal.cross(u);
    std::sort(face.begin(), face.end(), [&](int a, int b) {
      return std::atan2((verts[a] - c).dot(w), (verts[a] - c).dot(u)) <
             std::atan2((verts[b] - c).dot(w), (verts[b] - c).dot(u));
    });
    faces.push_back(std::move(face));
  }
  return ConvexPolyhedron(std::move(verts), std::move(faces));
}

void ConvexPolyhedron::build_derived() {
  normals_.clear();
  offsets_.clear();
  edges_.clear();
  for (const auto& face : faces_) {
    Vec3 nrm = newell_normal(vertices_, face);
    const double len = nrm.norm();
    if (!(len > 0.0)) throw GeometryError("a face has zero area");
    nrm /= len;
    double off = 0.0;
    for (int i : face) off += nrm.dot(vertices_[i]);
    normals_.push_back(nrm);
    offsets_.push_back(off / static_cast<double>(face.size()));
    for (size_t i = 0; i < face.size(); ++i) {
      const int a = face[i], b = face[(i + 1) % face.size()];
      if (a < b) edges_.push_back({a, b});
    }
  }
  topology_ = make_shape_topology(faces_, static_cast<int>(vertices_.size()));
  topology_edge_lengths_m_.clear();
  for (const ShapeTopology::Edge& e : topology_.edges)
    topology_edge_lengths_m_.push_back((vertices_[e.hi] - vertices_[e.lo]).norm());
  bounding_radius_m_ = 0.0;
  for (const Vec3& v : vertices_) bounding_radius_m_ = std::max(bounding_radius_m_, v.norm());
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : vertices_) mean += v;
  mean /= static_cast<double>(vertices_.size());
  inner_radius_m_ = INFINITY;
  for (size_t f = 0; f < normals_.size(); ++f)
    inner_radius_m_ = std::min(inner_radius_m_, offsets_[f] - normals_[f].dot(mean));
  min_face_offset_m_ = INFINITY;
  for (double o : offsets_) min_face_offset_m_ = std::min(min_face_offset_m_, o);
}

MassProperties ConvexPolyhedron::mass_properties() const {
  // signed tetrahedra (r, a, b, c) over a fan of every face, with r the vertex
  // mean: integrating about a point inside keeps the parallel-axis shift exact
  Vec3 r = Vec3::Zero();
  for (const Vec3& v : vertices_) r += v;
  r /= static_cast<double>(vertices_.size());
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // integral of x x^T over the solid, x relative to r
  for (const auto& face : faces_) {
    const Vec3 a = vertices_[face[0]] - r;
    for (size_t i = 1; i + 1 < face.size(); ++i) {
      const Vec3 b = vertices_[face[i]] - r;
      const Vec3 c = vertices_[face[i + 1]] - r;
      const double v = a.dot(b.cross(c)) / 6.0;
      const Vec3 s = a + b + c;
      volume += v;
      first += v * s / 4.0;
      second += (v / 20.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  }
  MassProperties mp;
  mp.volume_m3 = volume;
  if (volume == 0.0) return mp;
  const Vec3 offset = first / volume;
  mp.centroid_m = r + offset;
  const Mat3 central = second - volume * offset * offset.transpose();
  mp.inertia_per_density_m5 = central.trace() * Mat3::Identity() - central;
  return mp;
}

ConvexPolyhedron ConvexPolyhedron::transformed(const Mat3& rotation, const Vec3& translation_m,
                                               double scale) const {
  ConvexPolyhedron out = *this;
  for (Vec3& v : out.vertices_) v = scale * (rotation * v) + translation_m;
  if (scale < 0.0 || rotation.determinant() < 0.0)
    for (auto& f : out.faces_) std::reverse(f.begin(), f.end());
  out.build_derived();
  return out;
}

bool ConvexPolyhedron::contains(const Vec3& p, double tol_m) const {
  for (size_t f = 0; f < normals_.size(); ++f)
    if (normals_[f].dot(p) - offsets_[f] > tol_m) return false;
  return true;
}

PrincipalShape to_principal_frame(const ConvexPolyhedron& input) {
  const MassProperties mp = input.mass_properties();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia_per_density_m5);  // ascending eigenvalues
  Mat3 axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  const double scale = std::cbrt(1.0 / mp.volume_m3);
  PrincipalShape out;
  out.rotation_from_input = axes.transpose();
  out.scale_from_input = scale;
  out.shape = input.transformed(Mat3::Identity(), -mp.centroid_m, 1.0)
                  .transformed(out.rotation_from_input, Vec3::Zero(), scale);
  out.inertia_per_density_m5 = eig.eigenvalues() * std::pow(scale, 5);
  return out;
}

}  // namespace dem
