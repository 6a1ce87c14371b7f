// The contact law: the seed paper's Table II constants (KN, KS, phi, beta_d) with
// a volume (Winkler) normal force calibrated so that a face contact of a particle
// of size d has the normal stiffness KN, incremental shear spring KS, Coulomb
// friction, viscous damping as a ratio of critical. See docs/contact-law.md.
#pragma once

#include <cmath>
#include <numbers>

#include "dem/common_plane.h"
#include "dem/contact_mass.h"
#include "dem/types.h"

namespace dem {

struct ContactParameters {
  double normal_stiffness_N_m = 1.30e5;  // KN
  double shear_stiffness_N_m = 1.02e5;   // KS
  double friction_deg = 35.0;            // phi: Coulomb limit tan(phi)
  double damping_ratio = 0.02;           // beta_d: fraction of critical, normal and shear
  // mu_r: an elastic-plastic rolling torque limited to mu_r F_n R, R = half the reference
  // size (0: none, as in the paper; the `rolling_resistance` effect of docs/analysis.md)
  double rolling_resistance = 0.0;
  // The normal force of the Coulomb limit: the elastic force alone (true) or with the
  // normal dashpot's (false, the default): a dashpot that lowers the limit while a
  // contact opens lets a vibrating contact slip a little at every opening
  bool coulomb_on_elastic_force = false;

  double friction_coefficient() const { return std::tan(friction_deg * std::numbers::pi / 180.0); }
};

// What a contact carries from step to step.
struct ContactHistory {
  Vec3 shear_force_N = Vec3::Zero();  // elastic shear force on B, in the common plane
  Vec3 last_normal = Vec3::Zero();    // the plane's normal when shear_force_N was last updated
  double twist_torque_N_m = 0.0;      // elastic torsion of the patch about the normal (on B)
  Vec3 rolling_torque_N_m = Vec3::Zero();  // elastic rolling resistance, in the plane (on B)
};

struct ContactForce {
  Vec3 force_on_b_N = Vec3::Zero();  // force on B; A gets the opposite
  Vec3 torque_on_b_N_m = Vec3::Zero();  // couple on B besides the force's moment; A gets the opposite
  double normal_force_N = 0.0;
};

// normal elastic force (N) and its stiffness d F / d depth (N/m)
struct NormalSpring {
  double force_N = 0.0;
  double stiffness_N_m = 0.0;
  double patch_area_m2 = 0.0;  // contact area
};

// The Winkler spring of an overlap of volume V and contact area S (from contact
// detection): F = k_w V, k = k_w S, with k_w = KN / d_ref^2 (N/m^3) so that a face
// of a size-d cube pressed flat has the stiffness KN.
NormalSpring normal_spring(const ContactParameters& p, const ContactGeometry& g, double size_ref_m);

// The couple of a contact patch (N m, on B), which a single contact point lacks:
// - rocking damping: the Winkler foundation's dashpots spread over the patch resist
//   relative rotation about in-plane axes (rocking stiffness k_w A^2 / (4 pi), a disc
//   of area A), damped at the ratio beta_d;
// - torsion about the normal: the shear springs spread over the patch give a
//   torsional spring KS A / (2 pi) with history, damped at beta_d, limited by
//   Coulomb at tan(phi) F_n r, r = (2/3) sqrt(A / pi) (uniform pressure on a disc).
// - rolling resistance (only when p.rolling_resistance > 0): an elastic spring of the
//   rocking stiffness on the relative rolling rotation, with history, limited to
//   mu_r F_n rolling_radius (Iwashita & Oda's kind of model, without its own dashpot:
//   the rocking damping above acts on the same motion).
// inertia_kg_m2: the smaller principal moment of the pair (reduced for two particles).
Vec3 patch_couple(const ContactParameters& p, double friction_coefficient, const NormalSpring& spring,
                  double normal_force_N, const Vec3& normal, const Vec3& relative_angular_velocity_rad_s,
                  double inertia_kg_m2, double rolling_radius_m, double dt_s, ContactHistory& history);

// Force on B at one contact for this step.
//   spring: the elastic normal force and its stiffness; normal: unit, from A to B
//   relative_velocity_m_s: velocity of B's material point minus A's at the contact point
//   a, b: the two bodies as seen from the contact point; each dashpot is tuned to the
//   effective mass along its own direction (the normal, the sliding direction)
// Updates the shear history (transported onto the current plane first).
//   friction_coefficient: tan(phi), passed in so the hot loop computes no tangent
ContactForce contact_force(const ContactParameters& p, double friction_coefficient, const NormalSpring& spring,
                           const Vec3& normal, const Vec3& relative_velocity_m_s, const ContactBody& a,
                           const ContactBody& b, double dt_s, ContactHistory& history);

}  // namespace dem
