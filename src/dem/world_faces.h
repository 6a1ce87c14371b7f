// The face planes of a placed body in world coordinates:
// normal_world = R n_body, offset_world = scale offset_body + normal_world . position.
// Seen (or computed) once per contact query and shared by the stages that need them.
#pragma once

#include <stdexcept>

#include "dem/common_plane.h"

namespace dem {

// one face plane in the world; the only place that computes it, so that planes
// kept per step (PlacedConvex::world_face_normals) and planes computed per
// query have the same bits
inline void place_face_plane(const Mat3& rotation, const Vec3& position_m, double scale, const Vec3& body_normal,
                             double body_offset_m, Vec3& normal, double& offset_m) {
  normal = rotation * body_normal;
  offset_m = scale * body_offset_m + normal.dot(position_m);
}

// A view of the face planes where the caller keeps them per step
// (PlacedConvex::world_face_normals): no copy per query; else computed into
// its own storage. Not copyable: the view may point into that storage.
class WorldFaces {
 public:
  static constexpr int kMax = 64;  // a convex hull of <= 32 vertices has <= 60 faces
  int count = 0;
  const Vec3* normal = nullptr;      // normal[f].dot(x) <= offset_m[f] inside
  const double* offset_m = nullptr;

  explicit WorldFaces(const PlacedConvex& body) {
    const auto& normals = body.shape->face_normals();
    const auto& offsets = body.shape->face_offsets();
    if (normals.size() > kMax) throw std::length_error("WorldFaces: more than 64 faces");
    count = static_cast<int>(normals.size());
    if (body.world_face_normals.size() == normals.size() && body.world_face_offsets_m.size() == normals.size()) {
      normal = body.world_face_normals.data();
      offset_m = body.world_face_offsets_m.data();
      return;
    }
    const Mat3 r = body.pose.orientation.toRotationMatrix();
    for (int f = 0; f < count; ++f)
      place_face_plane(r, body.pose.position_m, body.scale, normals[static_cast<size_t>(f)],
                       offsets[static_cast<size_t>(f)], own_normal_[f], own_offset_m_[f]);
    normal = own_normal_;
    offset_m = own_offset_m_;
  }
  WorldFaces(const WorldFaces&) = delete;
  WorldFaces& operator=(const WorldFaces&) = delete;

 private:
  Vec3 own_normal_[kMax];
  double own_offset_m_[kMax];
};

}  // namespace dem
