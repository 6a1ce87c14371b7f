#include "scene/planar_pose.h"

namespace scene {

dem::Pose PlanarPose::to_pose(double y_m) const {
  dem::Pose pose;
  pose.position_m = dem::Vec3(x_m, y_m, z_m);
  pose.orientation = dem::Quat(Eigen::AngleAxisd(-pitch_rad, dem::Vec3::UnitY()));
  return pose;
}

}  // namespace scene
