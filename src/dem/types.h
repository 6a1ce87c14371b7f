// Basic math types of the engine. SI units throughout (m, kg, s, N).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// A rigid placement: world point = position + rotation * body point.
struct Pose {
  Vec3 position_m = Vec3::Zero();
  Quat orientation = Quat::Identity();

  Vec3 to_world(const Vec3& body_point) const { return position_m + orientation * body_point; }
};

}  // namespace dem
