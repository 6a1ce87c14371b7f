// The contact law of the seed paper's Table II: linear normal and shear springs,
// Coulomb friction, viscous damping as a ratio of critical. See docs/contact-law.md.
#pragma once

#include <cmath>
#include <numbers>

#include "dem/types.h"

namespace dem {

struct ContactParameters {
  double normal_stiffness_N_m = 1.30e5;  // KN
  double shear_stiffness_N_m = 1.02e5;   // KS
  double friction_deg = 35.0;            // phi: Coulomb limit tan(phi)
  double damping_ratio = 0.02;           // beta_d: fraction of critical, normal and shear

  double friction_coefficient() const { return std::tan(friction_deg * std::numbers::pi / 180.0); }
};

// What a contact carries from step to step.
struct ContactHistory {
  Vec3 shear_force_N = Vec3::Zero();  // elastic shear force on B, in the common plane
  Vec3 last_normal = Vec3::Zero();    // the plane's normal when shear_force_N was last updated
};

struct ContactForce {
  Vec3 force_on_b_N = Vec3::Zero();  // force on B; A gets the opposite
  double normal_force_N = 0.0;
  bool sliding = false;
};

// Force on B at one contact for this step.
//   overlap_m: penetration depth (> 0); normal: unit, from A to B
//   relative_velocity_m_s: velocity of B's material point minus A's at the contact point
//   effective_mass_kg: m_a m_b / (m_a + m_b); a kinematic body counts as infinite mass
// Updates the shear history (transported onto the current plane first).
ContactForce contact_force(const ContactParameters& p, double overlap_m, const Vec3& normal,
                           const Vec3& relative_velocity_m_s, double effective_mass_kg, double dt_s,
                           ContactHistory& history);

}  // namespace dem
