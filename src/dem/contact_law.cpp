#include "dem/contact_law.h"

#include <algorithm>

namespace dem {
namespace {

// past this turn of the common plane in one step the stored shear force no longer
// means anything (the contacting features changed): start afresh
constexpr double kResetCosine = 0.7071067811865476;  // 45 deg

}  // namespace

ContactForce contact_force(const ContactParameters& p, double friction_coefficient, const NormalSpring& spring,
                           const Vec3& normal, const Vec3& relative_velocity_m_s, double effective_mass_kg,
                           double dt_s, ContactHistory& history) {
  ContactForce out;
  const double vn = relative_velocity_m_s.dot(normal);  // > 0: separating
  const Vec3 vt = relative_velocity_m_s - vn * normal;

  // normal: the elastic force plus a dashpot tuned to its current stiffness; never attractive
  const double cn = 2.0 * p.damping_ratio * std::sqrt(effective_mass_kg * spring.stiffness_N_m);
  out.normal_force_N = std::max(0.0, spring.force_N - cn * vn);

  // transport the shear history onto the current plane, keeping its magnitude
  Vec3 shear = history.shear_force_N;
  if (history.last_normal.dot(normal) < kResetCosine) {
    shear.setZero();
  } else {
    const double magnitude = shear.norm();
    shear -= shear.dot(normal) * normal;
    const double projected = shear.norm();
    if (projected > 0.0) shear *= magnitude / projected;
  }
  // incremental shear displacement vt * dt; the spring pulls against it
  shear -= p.shear_stiffness_N_m * dt_s * vt;

  const double limit = friction_coefficient * out.normal_force_N;
  const double cs = 2.0 * p.damping_ratio * std::sqrt(effective_mass_kg * p.shear_stiffness_N_m);
  Vec3 tangential = shear - cs * vt;
  const double t_norm = tangential.norm();
  if (t_norm > limit) {
    // Coulomb slip: the elastic part is cut back so that the total sits on the limit
    out.sliding = true;
    tangential = t_norm > 0.0 ? Vec3(tangential * (limit / t_norm)) : Vec3::Zero();
    shear = tangential;
  }
  history.shear_force_N = shear;
  history.last_normal = normal;
  out.force_on_b_N = out.normal_force_N * normal + tangential;
  return out;
}

}  // namespace dem
