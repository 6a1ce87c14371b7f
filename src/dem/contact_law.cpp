#include "dem/contact_law.h"

#include <algorithm>
#include <numbers>

namespace dem {
namespace {

// past this turn of the common plane in one step the stored shear force no longer
// means anything (the contacting features changed): start afresh
constexpr double kResetCosine = 0.7071067811865476;  // 45 deg

}  // namespace

NormalSpring normal_spring(const ContactParameters& p, const ContactGeometry& g, double size_ref_m) {
  const double k_w = p.normal_stiffness_N_m / (size_ref_m * size_ref_m);
  return {k_w * g.overlap_volume_m3, k_w * g.contact_area_m2, g.contact_area_m2};
}

Vec3 patch_couple(const ContactParameters& p, double friction_coefficient, const NormalSpring& spring,
                  double normal_force_N, const Vec3& normal, const Vec3& relative_angular_velocity_rad_s,
                  double inertia_kg_m2, double rolling_radius_m, double dt_s, ContactHistory& history) {
  const double area = spring.patch_area_m2;
  const double spin_rad_s = relative_angular_velocity_rad_s.dot(normal);
  const Vec3 rocking_rad_s = relative_angular_velocity_rad_s - spin_rad_s * normal;
  const double k_rock = spring.stiffness_N_m * area / (4.0 * std::numbers::pi);  // N m / rad
  const Vec3 rocking_damping = -2.0 * p.damping_ratio * std::sqrt(inertia_kg_m2 * k_rock) * rocking_rad_s;

  const double k_twist = p.shear_stiffness_N_m * area / (2.0 * std::numbers::pi);  // N m / rad
  double twist = history.twist_torque_N_m - k_twist * spin_rad_s * dt_s;
  const double total = twist - 2.0 * p.damping_ratio * std::sqrt(inertia_kg_m2 * k_twist) * spin_rad_s;
  const double limit = friction_coefficient * normal_force_N * (2.0 / 3.0) * std::sqrt(area / std::numbers::pi);
  double twist_total = total;
  if (std::abs(total) > limit) {
    twist_total = std::copysign(limit, total);
    twist = twist_total;
  }
  history.twist_torque_N_m = twist;

  Vec3 rolling = Vec3::Zero();
  if (p.rolling_resistance > 0.0) {
    rolling = history.rolling_torque_N_m;
    rolling -= rolling.dot(normal) * normal;  // stays in the plane as the plane turns
    rolling -= k_rock * dt_s * rocking_rad_s;
    const double rolling_limit = p.rolling_resistance * normal_force_N * rolling_radius_m;
    const double magnitude = rolling.norm();
    if (magnitude > rolling_limit) rolling *= magnitude > 0.0 ? rolling_limit / magnitude : 0.0;
    history.rolling_torque_N_m = rolling;
  }
  return rocking_damping + twist_total * normal + rolling;
}

ContactForce contact_force(const ContactParameters& p, double friction_coefficient, const NormalSpring& spring,
                           const Vec3& normal, const Vec3& relative_velocity_m_s, const ContactBody& a,
                           const ContactBody& b, double dt_s, ContactHistory& history) {
  ContactForce out;
  const double vn = relative_velocity_m_s.dot(normal);  // > 0: separating
  const Vec3 vt = relative_velocity_m_s - vn * normal;

  // normal: the elastic force plus a dashpot tuned to its current stiffness; never attractive
  const double cn = 2.0 * p.damping_ratio * std::sqrt(effective_mass_kg(a, b, normal) * spring.stiffness_N_m);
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

  const double limit =
      friction_coefficient * (p.coulomb_on_elastic_force ? std::max(0.0, spring.force_N) : out.normal_force_N);
  // the shear dashpot acts along the sliding direction (no sliding: no damping force)
  const double vt_norm = vt.norm();
  const double cs = vt_norm > 0.0 ? 2.0 * p.damping_ratio *
                                        std::sqrt(effective_mass_kg(a, b, vt / vt_norm) * p.shear_stiffness_N_m)
                                  : 0.0;
  Vec3 tangential = shear - cs * vt;
  const double t_norm = tangential.norm();
  if (t_norm > limit) {
    // Coulomb slip: the elastic part is cut back so that the total sits on the limit
    tangential = t_norm > 0.0 ? Vec3(tangential * (limit / t_norm)) : Vec3::Zero();
    shear = tangential;
  }
  history.shear_force_N = shear;
  history.last_normal = normal;
  out.force_on_b_N = out.normal_force_N * normal + tangential;
  return out;
}

}  // namespace dem
