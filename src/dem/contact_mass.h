// The effective mass of a contact along a direction u: the mass that an impulse
// along u at the contact point sees, 1/m_u = sum over the two bodies of
// 1/m + (r x u) . I^-1 (r x u), with r = contact point - centroid and I the
// body's inertia in the world frame. The contact dashpots are tuned to it, so
// that beta_d is the damping ratio of the motion they act on: for a contact far
// from the line through the centroid (a flat grain pressed at one end, a grain
// wedged between the floor and a wall) the point moves mostly by rotating, and
// m_u is a fraction of m (a quarter for the end of a slender bar).
#pragma once

#include "dem/types.h"

namespace dem {

struct ContactBody {
  double inverse_mass_1_kg = 0.0;                 // 1/m; 0 for a kinematic body (infinitely heavy)
  Vec3 lever_m = Vec3::Zero();                    // r: contact point - centroid
  Quat orientation = Quat::Identity();            // principal (body) frame to world
  Vec3 inverse_inertia_1_kg_m2 = Vec3::Zero();    // 1/I about the principal axes; 0: kinematic
};

namespace detail {
inline double inverse_mass_along(const ContactBody& body, const Vec3& direction) {
  // (r x u) in the principal frame, where I^-1 is diagonal
  const Vec3 arm = body.orientation.conjugate() * body.lever_m.cross(direction);
  return body.inverse_mass_1_kg + arm.cwiseProduct(arm).dot(body.inverse_inertia_1_kg_m2);
}
}  // namespace detail

// direction: unit. Inline, so that the bodies, built just before the call, stay in registers:
// out of line, reading them back from the stack stalled on store forwarding (perf on the
// 17 000 bed, 2 threads: 5.5 % of the time in this sum, most of it on one load)
inline double effective_mass_kg(const ContactBody& a, const ContactBody& b, const Vec3& direction) {
  return 1.0 / (detail::inverse_mass_along(a, direction) + detail::inverse_mass_along(b, direction));
}

}  // namespace dem
