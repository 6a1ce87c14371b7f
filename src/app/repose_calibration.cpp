#include "app/repose_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace app {

ReposeCalibration calibrate_repose(const ReposeSearch& s, const std::function<double(double)>& slope_of) {
  ReposeCalibration out;
  const auto trial = [&](double phi) {
    const double slope = slope_of(phi);
    out.trials.push_back({phi, slope});
    if (out.trials.size() == 1 || std::abs(slope - s.target_deg) < std::abs(out.slope_deg - s.target_deg)) {
      out.friction_deg = phi;
      out.slope_deg = slope;
    }
    return slope - s.target_deg;  // the miss
  };
  const auto hit = [&](double miss) { return std::abs(miss) <= s.tolerance_deg; };
  const auto budget_left = [&] { return static_cast<int>(out.trials.size()) < s.max_trials; };

  // bracket: step from the start in the direction that reduces the miss
  double a = std::clamp(s.start_deg, s.min_deg, s.max_deg), fa = trial(a);
  if (hit(fa)) return out.converged = true, out.message = "the start hit the target", out;
  double b = a, fb = fa;
  double step = fa > 0 ? -s.step_deg : s.step_deg;  // too steep: less friction
  while (budget_left()) {
    b = std::clamp(a + step, s.min_deg, s.max_deg);
    if (b == a) return out.message = "the target lies outside the allowed friction range", out;
    fb = trial(b);
    if (hit(fb)) return out.converged = true, out.message = "hit while bracketing", out;
    if ((fa > 0) != (fb > 0)) break;  // bracketed
    a = b, fa = fb;
    step *= 2.0;
  }
  if ((fa > 0) == (fb > 0)) return out.message = "no bracket within the trial budget", out;
  // regula falsi with the Illinois halving: an end kept twice has its miss halved
  int kept = 0;
  while (budget_left()) {
    const double c = b - fb * (b - a) / (fb - fa);
    const double fc = trial(c);
    if (hit(fc)) return out.converged = true, out.message = "converged", out;
    if ((fc > 0) == (fb > 0)) {
      b = c, fb = fc;
      if (++kept >= 2) fa *= 0.5;
    } else {
      a = b, fa = fb;
      b = c, fb = fc;
      kept = 0;
    }
  }
  out.message = "the trial budget ran out before the slope came within the tolerance";
  return out;
}

}  // namespace app
