#include "dem/small_angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace dem {
namespace {

// error in units in the last place of the double result, against long double (64-bit mantissa) libm
double ulps(double got, long double exact) {
  const double spacing = std::nextafter(std::abs(static_cast<double>(exact)), INFINITY) - std::abs(static_cast<double>(exact));
  return static_cast<double>(std::abs(static_cast<long double>(got) - exact) / spacing);
}

TEST(SmallAngle, SinAndCosAreWithinOneUlpOverTheWholeRange) {
  std::mt19937_64 rng(7);
  // log-uniform magnitudes from 1e-9 rad to the limit, both signs, and the limit itself
  std::uniform_real_distribution<double> log_size(std::log(1e-9), std::log(kSmallAngle_rad));
  double worst_sin = 0.0, worst_cos = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    double x = i == 0 ? kSmallAngle_rad : std::exp(log_size(rng));
    if (i % 2 == 1) x = -x;
    double s = 0.0, c = 0.0;
    small_angle_sincos(x, s, c);
    worst_sin = std::max(worst_sin, ulps(s, std::sin(static_cast<long double>(x))));
    worst_cos = std::max(worst_cos, ulps(c, std::cos(static_cast<long double>(x))));
  }
  // without the x^7 / 5040 term sin is 1 664 ulp off at the limit (checked); libm is within 1
  EXPECT_LE(worst_sin, 1.0);
  EXPECT_LE(worst_cos, 1.0);
  std::printf("worst: sin %.3f ulp, cos %.3f ulp\n", worst_sin, worst_cos);
}

TEST(SmallAngle, LargerAnglesAreLibmsToTheBit) {
  for (double x : {std::nextafter(kSmallAngle_rad, 1.0), -0.2, 1.0, 3.0, -7.5}) {
    double s = 0.0, c = 0.0;
    small_angle_sincos(x, s, c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
}

TEST(SmallAngle, ZeroAndSignsAreExact) {
  double s = 1.0, c = 0.0;
  small_angle_sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  double s1 = 0.0, c1 = 0.0, s2 = 0.0, c2 = 0.0;
  small_angle_sincos(1e-3, s1, c1);
  small_angle_sincos(-1e-3, s2, c2);
  EXPECT_EQ(s1, -s2);  // odd
  EXPECT_EQ(c1, c2);   // even
}

}  // namespace
}  // namespace dem
