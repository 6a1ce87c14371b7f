#include "scene/settling.h"

#include <algorithm>

namespace scene {

Motion measure_motion(const dem::State& state) {
  const dem::Particles& p = state.particles;
  Motion m;
  double energy_J = 0.0, mass_kg = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double speed = p.velocity_m_s[i].norm();
    m.max_speed_m_s = std::max(m.max_speed_m_s, speed);
    // rotational energy L.w/2 in the body frame: L_body^2 / (2 I)
    const dem::Vec3 l_body = p.orientation[i].conjugate() * p.angular_momentum_kg_m2_s[i];
    const double rot_J = 0.5 * (l_body.array().square() / p.inertia_kg_m2[i].array()).sum();
    energy_J += 0.5 * p.mass_kg[i] * speed * speed + rot_J;
    mass_kg += p.mass_kg[i];
  }
  if (mass_kg > 0.0) m.kinetic_energy_J_kg = energy_J / mass_kg;
  return m;
}

void SettleWatch::start(double time_s) {
  stage_start_s = time_s;
  quiet_since_s = -1.0;
  next_check_s = time_s;
}

bool SettleWatch::settled(const SettleCriteria& c, double time_s) const {
  return quiet_since_s >= 0.0 && time_s - quiet_since_s >= c.hold_s && time_s - stage_start_s >= c.min_s;
}

bool SettleWatch::done(const SettleCriteria& c, const dem::State& state) {
  const double t = state.time_s;
  if (t + 1e-12 < next_check_s) return false;
  next_check_s = t + c.check_interval_s;
  const Motion m = measure_motion(state);
  const bool quiet = m.max_speed_m_s < c.max_speed_m_s && m.kinetic_energy_J_kg < c.kinetic_energy_J_kg;
  if (!quiet)
    quiet_since_s = -1.0;
  else if (quiet_since_s < 0.0)
    quiet_since_s = t;
  return settled(c, t) || t - stage_start_s >= c.max_s;
}

}  // namespace scene
