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

// checks the state for NaN, runaway speeds and escaped particles; throws SimulationError
void check_health(const Model& model, const State& state);

}  // namespace dem
