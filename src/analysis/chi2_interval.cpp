#include "analysis/chi2_interval.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace analysis {

namespace {

// the first theta from value towards edge where chi2 reaches target, or nothing
bool crossing(const std::function<double(double)>& chi2, double value, double edge, double target, double step,
              double& at) {
  const double direction = edge > value ? 1.0 : -1.0;
  double inside = value;
  for (double theta = value; direction * (edge - theta) > 0.0;) {
    theta = direction > 0.0 ? std::min(edge, theta + step) : std::max(edge, theta - step);
    if (chi2(theta) >= target) {
      double lo = inside, hi = theta;  // chi2(lo) < target <= chi2(hi)
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        (chi2(mid) < target ? lo : hi) = mid;
      }
      at = 0.5 * (lo + hi);
      return true;
    }
    inside = theta;
  }
  return false;
}

}  // namespace

double chi2_interval_half_width(const std::function<double(double)>& chi2, double value, double min, double max,
                                double level, int steps) {
  const double target = chi2(value) + level;
  const double step = (max - min) / std::max(1, steps);
  double lower = min, upper = max;
  const bool below = crossing(chi2, value, min, target, step, lower);
  const bool above = crossing(chi2, value, max, target, step, upper);
  if (!below && !above) return std::numeric_limits<double>::infinity();
  return 0.5 * (upper - lower);
}

}  // namespace analysis
