// sin and cos of the small angles the integrator turns bodies by in one step
// (|x| ~ 1e-5..1e-2 rad): a short polynomial instead of libm's general sincos,
// which costs ~90 instructions per call and is called 5 times per particle and
// step (the splitting's sub-rotations). Below the threshold the bits also no longer
// depend on the libm a build links.
#pragma once

#include <cmath>

namespace dem {

// Taylor polynomials are used for |x| <= kSmallAngle_rad; past it, std::sin/cos.
// Their truncation there, x^11 / 11! against sin x and x^10 / 10! against cos x,
// is below 1e-21 relative: what remains is the round-off of Horner's evaluation
// (about one unit in the last place, tests/dem/small_angle_test.cpp).
inline constexpr double kSmallAngle_rad = 1.0 / 32.0;

inline void small_angle_sincos(double x_rad, double& sin_x, double& cos_x) {
  if (!(std::abs(x_rad) <= kSmallAngle_rad)) {
    sin_x = std::sin(x_rad);
    cos_x = std::cos(x_rad);
    return;
  }
  const double x2 = x_rad * x_rad;
  // the leading term added last, so that the correction's round-off is relative to it
  sin_x = x_rad + x_rad * x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0))));
  cos_x = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0))));
}

}  // namespace dem
