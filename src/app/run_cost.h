// A run's cost, estimated at start-up from the scene alone: the steps the pile protocol
// and the dig may take at most, times the particles the pile box holds. A tiny time step
// (time_step_fraction=1e-300, an absurd stiffness) would otherwise start a run that never
// ends; beyond kMaxParticleSteps the run is refused unless the user allows it.
#pragma once

#include "app/run_settings.h"
#include "scene/config.h"

namespace app {

// about 3 weeks of one core at the engine's 500 000 particle-steps per second
inline constexpr double kMaxParticleSteps = 1e12;

struct RunCost {
  double steps = 0.0;      // simulated time at most, over the time step
  double particles = 0.0;  // the pile box filled to the fill height
  double particle_steps() const { return steps * particles; }
};

RunCost estimate_run_cost(const RunSettings& settings);

// Throws scene::InputError naming the time step's key when the estimate exceeds
// kMaxParticleSteps and allowed is false.
void check_run_cost(const RunSettings& settings, const scene::Config& cfg, bool allowed);

}  // namespace app
