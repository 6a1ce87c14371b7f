// Judging that particles have come to rest: by the kinetic energy and the fastest
// particle, not by a fixed time (docs/scene-format.md, pile.settle).
#pragma once

#include "dem/state.h"
#include "scene/pile_settings.h"

namespace scene {

struct Motion {
  double max_speed_m_s = 0.0;
  double kinetic_energy_J_kg = 0.0;  // translational + rotational kinetic energy / total mass
};

Motion measure_motion(const dem::State& state);

// Feeds one check after another; says when the criteria have held for hold_s.
// Plain data, so that it is saved and restored with a run's progress.
struct SettleWatch {
  double stage_start_s = 0.0;
  double quiet_since_s = -1.0;  // < 0: not quiet at the last check
  double next_check_s = 0.0;

  void start(double time_s);
  // true once settled (or past max_s); call every step, it checks when due
  bool done(const SettleCriteria& c, const dem::State& state);
  bool settled(const SettleCriteria& c, double time_s) const;  // as opposed to timed out
};

}  // namespace scene
