// The clock shift that lays a simulated bucket path onto a measured one. When a run
// follows the same prescribed path as the measured dig, the path is the one clock both
// share: aligning by it keeps each run's contact time (which depends on its pile) out
// of the comparison, and keeps a lag between the force record and the trajectory
// visible (a force-based time 0 absorbs it).
#pragma once

#include <optional>

#include "analysis/record.h"

namespace analysis {

struct PathShift {
  double shift_s = 0.0;   // simulated time - shift_s is on the measured clock
  double rms_m = 0.0;     // mismatch of the overlaid paths (x, z and pitch x kPitchArm_m)
  std::size_t samples = 0;
};

// Lever arm that turns a pitch mismatch into a length: a tooth 0.2 m from the hinge.
inline constexpr double kPitchArm_m = 0.2;

// The shift within [guess_s - search_s, guess_s + search_s] that minimises the rms
// mismatch of the paths over the measured samples they share. Empty when either
// record has no trajectory, the measured path does not move (no shift is defined),
// or they share fewer than 20 samples.
std::optional<PathShift> best_path_shift(const Record& measured, const Record& simulated, double guess_s,
                                         double search_s = 1.5);

}  // namespace analysis
