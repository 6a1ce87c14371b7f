// The leapfrog's period-two limit cycle: a mode whose w dt exceeds the stable limit
// turns the velocity round at every step instead of growing without bound once a
// contact opens or slips in each swing. Seen as grains whose velocity or angular
// velocity reverses over a single step, which real motion at the step's scale does not do.
#pragma once

#include "dem/state.h"

namespace dem {

struct PeriodTwoMotion {
  int grains = 0;       // grains whose velocity or angular velocity reversed
  int translating = 0;  // of them, the velocity reversed
  int rotating = 0;     // of them, the angular velocity reversed
  double energy_share = 0.0;     // their share of the kinetic energy (translation and rotation) after the step
  double kinetic_energy_J_kg = 0.0;  // of all grains, per unit mass, after the step
};

// Compares the grains of two states one step apart (same particles, same order). A grain
// counts when its speed, or its angular speed times half its size, exceeds min_speed_m_s
// in both states and the two vectors point more than 120 degrees apart.
PeriodTwoMotion period_two_motion(const State& before, const State& after, double min_speed_m_s = 0.005);

}  // namespace dem
