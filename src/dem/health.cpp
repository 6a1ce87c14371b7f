// Blow-up detection: a diagnosis people can act on, not a crash later.
#include <cmath>
#include <sstream>

#include "dem/step.h"

namespace dem {

void check_particles_in_domain(const Model& model, const State& state) {
  const Particles& p = state.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position_m[i];
    const bool inside = (x.array() >= model.domain_min_m.array()).all() && (x.array() <= model.domain_max_m.array()).all();
    if (inside) continue;  // false for a NaN too
    std::ostringstream why;
    if (x.allFinite())
      why << "particle " << i << " left the domain at (" << x.x() << ", " << x.y() << ", " << x.z() << ") m";
    else
      why << "particle " << i << " has a non-finite position";
    why << " at t = " << state.time_s << " s (step " << state.step << ")";
    throw SimulationError(why.str());
  }
}

void check_health(const Model& model, State& state) {
  const Particles& p = state.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position_m[i];
    const Vec3& v = p.velocity_m_s[i];
    const bool finite = x.allFinite() && v.allFinite() && p.angular_momentum_kg_m2_s[i].allFinite();
    const bool inside = (x.array() >= model.domain_min_m.array()).all() && (x.array() <= model.domain_max_m.array()).all();
    if (finite && inside && !(v.norm() > model.max_speed_m_s)) continue;  // healthy: no message to build
    std::ostringstream why;
    if (!finite) {
      why << "particle " << i << " has a non-finite position or velocity";
    } else if (v.norm() > model.max_speed_m_s) {
      why << "particle " << i << " moves at " << v.norm() << " m/s, above the limit of " << model.max_speed_m_s
          << " m/s (is dt = " << model.dt_s << " s too large for the stiffest contact?)";
    } else if ((x.array() < model.domain_min_m.array()).any() || (x.array() > model.domain_max_m.array()).any()) {
      why << "particle " << i << " left the domain at (" << x.x() << ", " << x.y() << ", " << x.z() << ") m";
    } else {
      continue;
    }
    why << " at t = " << state.time_s << " s (step " << state.step << ")";
    throw SimulationError(why.str());
  }
  double kinetic_J = 0.0, fall_J = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    kinetic_J += 0.5 * p.mass_kg[i] * p.velocity_m_s[i].squaredNorm();
    // allowance: falling 10 cm, or being set moving at 1 m/s (a tool, without gravity)
    fall_J += p.mass_kg[i] * (model.gravity_m_s2.norm() * 0.1 + 0.5);
  }
  const double before_J = state.checked_kinetic_energy_J;
  state.checked_kinetic_energy_J = kinetic_J;
  if (before_J >= 0.0 && kinetic_J > 100.0 * before_J + fall_J) {
    std::ostringstream why;
    why << "the kinetic energy jumped from " << before_J << " J to " << kinetic_J << " J since the last check, at t = "
        << state.time_s << " s (step " << state.step << "): contacts are injecting energy (time step too large?)";
    throw SimulationError(why.str());
  }
}

}  // namespace dem
