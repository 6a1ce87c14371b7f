// The face planes of a placed body in world coordinates, on the stack:
// normal_world = R n_body, offset_world = scale offset_body + normal_world . position.
// Computed once per contact query and shared by the stages that need them.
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

struct WorldFaces {
  static constexpr int kMax = 64;  // a convex hull of <= 32 vertices has <= 60 faces
  int count = 0;
  Vec3 normal[kMax];
  double offset_m[kMax];  // normal.dot(x) <= offset_m inside

  explicit WorldFaces(const PlacedConvex& body) {
    const auto& normals = body.shape->face_normals();
    const auto& offsets = body.shape->face_offsets();
    if (normals.size() > kMax) throw std::length_error("WorldFaces: more than 64 faces");
    count = static_cast<int>(normals.size());
    if (body.world_face_normals.size() == normals.size() && body.world_face_offsets_m.size() == normals.size()) {
      for (int f = 0; f < count; ++f) {
        normal[f] = body.world_face_normals[static_cast<size_t>(f)];
        offset_m[f] = body.world_face_offsets_m[static_cast<size_t>(f)];
      }
      return;
    }
    const Mat3 r = body.pose.orientation.toRotationMatrix();
    for (int f = 0; f < count; ++f)
      place_face_plane(r, body.pose.position_m, body.scale, normals[static_cast<size_t>(f)],
                       offsets[static_cast<size_t>(f)], normal[f], offset_m[f]);
  }
};

}  // namespace dem
