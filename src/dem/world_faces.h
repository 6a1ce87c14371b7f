// The face planes of a placed body in world coordinates, on the stack:
// normal_world = R n_body, offset_world = scale offset_body + normal_world . position.
// Computed once per contact query and shared by the stages that need them.
#pragma once

#include <stdexcept>

#include "dem/common_plane.h"

namespace dem {

struct WorldFaces {
  static constexpr int kMax = 64;  // a convex hull of <= 32 vertices has <= 60 faces
  int count = 0;
  Vec3 normal[kMax];
  double offset_m[kMax];  // normal.dot(x) <= offset_m inside

  explicit WorldFaces(const PlacedConvex& body) {
    const auto& normals = body.shape->face_normals();
    const auto& offsets = body.shape->face_offsets();
    if (normals.size() > kMax) throw std::length_error("WorldFaces: more than 64 faces");
    const Mat3 r = body.pose.orientation.toRotationMatrix();
    count = static_cast<int>(normals.size());
    for (int f = 0; f < count; ++f) {
      normal[f] = r * normals[f];
      offset_m[f] = body.scale * offsets[f] + normal[f].dot(body.pose.position_m);
    }
  }
};

}  // namespace dem
