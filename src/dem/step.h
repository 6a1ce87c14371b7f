// One time step of the engine. It reads like the table of contents of a DEM step.
#pragma once

#include <stdexcept>

#include "dem/model.h"
#include "dem/state.h"

namespace dem {

// Raised when the simulation blows up; the message says what, where and when.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void step(const Model& model, State& state);

// Checks the state for NaN, runaway speeds, escaped particles and a jump of the
// kinetic energy (more than 100 times the last check's plus, for every particle,
// the energy of falling 10 cm and of moving at 1 m/s: no flow, pour or dig does
// that within 100 steps);
// throws SimulationError. Records the kinetic energy for the next check.
void check_health(const Model& model, State& state);

// throws SimulationError if a particle is outside the model's domain or not finite:
// the neighbour grid and the particle order index cells by position, and a step can
// carry a grain off between two health checks
void check_particles_in_domain(const Model& model, const State& state);

}  // namespace dem
