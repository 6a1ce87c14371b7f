// The paper's trial and error, automated: find the interparticle friction angle phi at
// which the pile's slope hits a target angle. The slope rises with phi but not smoothly
// (every pile is one random realisation), so the search brackets the target and then
// takes secant steps kept inside the bracket (regula falsi, Illinois variant), stopping
// as soon as a trial's slope lies within the tolerance.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace app {

struct ReposeTrial {
  double friction_deg;
  double slope_deg;
};

struct ReposeCalibration {
  bool converged = false;
  double friction_deg = 0.0;  // of the trial closest to the target
  double slope_deg = 0.0;
  std::vector<ReposeTrial> trials;  // in the order made
  std::string message;              // why it stopped
};

struct ReposeSearch {
  double target_deg = 31.0;
  double tolerance_deg = 1.0;
  double start_deg = 35.0;   // the scene's phi
  double step_deg = 5.0;     // first move when the start misses
  double min_deg = 5.0, max_deg = 60.0;
  int max_trials = 8;
};

// slope_of(phi_deg): makes a pile with that friction and returns its slope (deg)
ReposeCalibration calibrate_repose(const ReposeSearch& search, const std::function<double(double)>& slope_of);

}  // namespace app
