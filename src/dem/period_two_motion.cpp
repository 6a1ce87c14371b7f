#include "dem/period_two_motion.h"

#include <stdexcept>

namespace dem {
namespace {

Vec3 angular_velocity_rad_s(const Particles& p, size_t i) {
  const Vec3 l_body = p.orientation[i].conjugate() * p.angular_momentum_kg_m2_s[i];
  return p.orientation[i] * Vec3(l_body.array() / p.inertia_kg_m2[i].array());
}

// both faster than min and more than 120 degrees apart (cos < -1/2)
bool reversed(const Vec3& a, const Vec3& b, double min) {
  return a.norm() > min && b.norm() > min && a.dot(b) < -0.5 * a.norm() * b.norm();
}

double kinetic_energy_J(const Particles& p, size_t i) {
  const Vec3 l_body = p.orientation[i].conjugate() * p.angular_momentum_kg_m2_s[i];
  return 0.5 * p.mass_kg[i] * p.velocity_m_s[i].squaredNorm() +
         0.5 * (l_body.array().square() / p.inertia_kg_m2[i].array()).sum();
}

}  // namespace

PeriodTwoMotion period_two_motion(const State& before, const State& after, double min_speed_m_s) {
  const Particles& a = before.particles;
  const Particles& b = after.particles;
  if (a.size() != b.size()) throw std::invalid_argument("period_two_motion: the two states hold different particles");
  PeriodTwoMotion m;
  double energy_J = 0.0, cycling_J = 0.0, mass_kg = 0.0;
  for (size_t i = 0; i < b.size(); ++i) {
    const double half_size_m = 0.5 * b.size_m[i];
    const bool moves = reversed(a.velocity_m_s[i], b.velocity_m_s[i], min_speed_m_s);
    const bool turns = reversed(half_size_m * angular_velocity_rad_s(a, i), half_size_m * angular_velocity_rad_s(b, i),
                                min_speed_m_s);
    const double e = kinetic_energy_J(b, i);
    energy_J += e;
    mass_kg += b.mass_kg[i];
    if (!moves && !turns) continue;
    ++m.grains;
    m.translating += moves;
    m.rotating += turns;
    cycling_J += e;
  }
  if (energy_J > 0.0) m.energy_share = cycling_J / energy_J;
  if (mass_kg > 0.0) m.kinetic_energy_J_kg = energy_J / mass_kg;
  return m;
}

}  // namespace dem
