// The contact law: the seed paper's Table II constants (KN, KS, phi, beta_d) with
// a volume (Winkler) normal force calibrated so that a face contact of a particle
// of size d has the normal stiffness KN, incremental shear spring KS, Coulomb
// friction, viscous damping as a ratio of critical. See docs/contact-law.md.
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

// normal elastic force (N) and its stiffness d F / d depth (N/m) of an overlap of
// volume V and cross-section S: F = k_w V, k = k_w S, k_w = KN / d_ref^2
struct NormalSpring {
  double force_N = 0.0;
  double stiffness_N_m = 0.0;
};
inline NormalSpring winkler_spring(const ContactParameters& p, double volume_m3, double area_m2, double size_ref_m) {
  const double k_w = p.normal_stiffness_N_m / (size_ref_m * size_ref_m);  // N/m^3
  return {k_w * volume_m3, k_w * area_m2};
}

// Force on B at one contact for this step.
//   spring: the elastic normal force and its stiffness; normal: unit, from A to B
//   relative_velocity_m_s: velocity of B's material point minus A's at the contact point
//   effective_mass_kg: m_a m_b / (m_a + m_b); a kinematic body counts as infinite mass
// Updates the shear history (transported onto the current plane first).
//   friction_coefficient: tan(phi), passed in so the hot loop computes no tangent
ContactForce contact_force(const ContactParameters& p, double friction_coefficient, const NormalSpring& spring,
                           const Vec3& normal, const Vec3& relative_velocity_m_s, double effective_mass_kg,
                           double dt_s, ContactHistory& history);

}  // namespace dem
