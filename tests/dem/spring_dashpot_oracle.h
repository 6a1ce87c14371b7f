// Independent oracle for impacts: the 1-D spring-dashpot with the no-tension clip
// (F = max(0, k x + c v), c = 2 beta sqrt(m k)), integrated by RK4 with a step 1000
// times finer than the contact time. Returns the rebound speed ratio.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dem::test {

inline double spring_dashpot_restitution(double mass_kg, double stiffness_N_m, double beta) {
  const double m = mass_kg, k = stiffness_N_m, c = 2.0 * beta * std::sqrt(m * k);
  auto accel = [&](double x, double v) { return std::max(0.0, k * x + c * v) / m; };  // x: overlap (m), v = dx/dt (approach)
  double x = 0.0, v = 0.5;  // approach speed (m/s); the ratio does not depend on it
  const double h = std::numbers::pi * std::sqrt(m / k) / 1000.0;
  do {  // state (x, v): dx/dt = v, dv/dt = -accel
    const double k1x = v, k1v = -accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = -accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = -accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = -accel(x + h * k3x, v + h * k3v);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  } while (x > 0.0);
  return -v / 0.5;
}

}  // namespace dem::test
