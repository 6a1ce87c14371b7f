#include "analysis/path_alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include <boost/math/tools/minima.hpp>

#include "analysis/resampling.h"

namespace analysis {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

struct Mismatch {
  double rms_m = 0.0;
  std::size_t samples = 0;
};

// rms distance between the measured pose at t and the simulated pose at t + shift_s
Mismatch mismatch(const Record& measured, const Record& simulated, double shift_s) {
  const double lo = simulated.time_s.front() - shift_s, hi = simulated.time_s.back() - shift_s;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const double t = measured.time_s[i];
    if (t < lo || t > hi) continue;
    const double dx = interpolate_linear(simulated.time_s, simulated.x_m, t + shift_s) - measured.x_m[i];
    const double dz = interpolate_linear(simulated.time_s, simulated.z_m, t + shift_s) - measured.z_m[i];
    const double dp =
        (interpolate_linear(simulated.time_s, simulated.pitch_deg, t + shift_s) - measured.pitch_deg[i]) * kDegToRad *
        kPitchArm_m;
    sum += dx * dx + dz * dz + dp * dp;
    ++n;
  }
  return {n > 0 ? std::sqrt(sum / static_cast<double>(n)) : INFINITY, n};
}

}  // namespace

std::optional<PathShift> best_path_shift(const Record& measured, const Record& simulated, double guess_s,
                                         double search_s) {
  constexpr std::size_t kMinSamples = 20;
  if (!measured.has_trajectory() || !simulated.has_trajectory() || measured.size() < kMinSamples ||
      simulated.size() < 2)
    return std::nullopt;
  const auto [x_lo, x_hi] = std::minmax_element(measured.x_m.begin(), measured.x_m.end());
  const auto [z_lo, z_hi] = std::minmax_element(measured.z_m.begin(), measured.z_m.end());
  if (*x_hi - *x_lo < 1e-3 && *z_hi - *z_lo < 1e-3) return std::nullopt;  // a path that never moves

  // coarse scan at the simulation's sampling step, then a Brent refinement (Boost.Math) in
  // the bracket around the best: the mismatch is smooth in the shift for linear
  // interpolants away from its kinks
  const double step_s = median_time_step_s(simulated);
  double best_shift = guess_s;
  Mismatch best = mismatch(measured, simulated, guess_s);
  for (double s = guess_s - search_s; s <= guess_s + search_s + 1e-12; s += step_s) {
    const Mismatch m = mismatch(measured, simulated, s);
    if (m.samples >= kMinSamples && m.rms_m < best.rms_m) best = m, best_shift = s;
  }
  if (best.samples < kMinSamples) return std::nullopt;
  std::uintmax_t iterations = 100;
  const double refined =
      boost::math::tools::brent_find_minima([&](double shift) { return mismatch(measured, simulated, shift).rms_m; },
                                            best_shift - step_s, best_shift + step_s,
                                            std::numeric_limits<double>::digits / 2, iterations)
          .first;
  const Mismatch m = mismatch(measured, simulated, refined);
  if (m.samples >= kMinSamples && m.rms_m <= best.rms_m) best = m, best_shift = refined;
  return PathShift{best_shift, best.rms_m, best.samples};
}

}  // namespace analysis
