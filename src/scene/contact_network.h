// The contact network of a State (force chains): every touching pair with its contact point
// and force, and each particle's contact-force sum, for output (ParaView). Worked out on a copy
// of the State by the step's own contact stages at the State's positions, so it is the same
// whether or not the State was just stepped or loaded from a checkpoint, and the State is
// left unchanged.
#pragma once

#include <vector>

#include "dem/model.h"
#include "dem/state.h"

namespace scene {

struct ContactLink {
  int particle_a = 0;
  int particle_b = -1;           // -1: a tool part (body, part)
  int body = -1, part = -1;      // for a tool part
  dem::Vec3 point_m = dem::Vec3::Zero();   // centre of the overlap region (world)
  dem::Vec3 normal = dem::Vec3::UnitZ();   // unit, from A to B
  dem::Vec3 force_on_b_N = dem::Vec3::Zero();  // A gets the opposite
  double normal_force_N = 0.0;   // force_on_b . normal: > 0 pushes the two apart
};

struct ContactNetwork {
  std::vector<ContactLink> links;  // particle pairs by (a, b), then tool contacts by (body, part, particle)
  std::vector<dem::Vec3> contact_force_N;         // per particle: the sum over its contacts
  std::vector<dem::Vec3> angular_velocity_rad_s;  // per particle, world frame
};

ContactNetwork contact_network(const dem::Model& model, const dem::State& state);

}  // namespace scene
