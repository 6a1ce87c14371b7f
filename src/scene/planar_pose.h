// The bucket's prescribed motion lives in the bin's vertical x-z plane: horizontal
// position x (along the digging direction), height z and pitch about the lateral y axis.
//
// Pitch sign: positive when the cutting edge rises, i.e. the bucket curls back to hold
// its load (a rotation of -pitch about +y in the right-handed x-forward, y-left, z-up frame).
#pragma once

#include "dem/types.h"

namespace scene {

struct PlanarPose {
  double x_m = 0.0;
  double z_m = 0.0;
  double pitch_rad = 0.0;

  // tool frame -> world: world = position + rotation * tool point
  dem::Pose to_pose(double y_m = 0.0) const;
};

struct PlanarVelocity {
  double vx_m_s = 0.0;
  double vz_m_s = 0.0;
  double pitch_rate_rad_s = 0.0;

  dem::Vec3 linear_m_s() const { return {vx_m_s, 0.0, vz_m_s}; }
  // angular velocity vector (rad/s) consistent with the pitch sign above
  dem::Vec3 angular_rad_s() const { return {0.0, -pitch_rate_rad_s, 0.0}; }
};

}  // namespace scene
