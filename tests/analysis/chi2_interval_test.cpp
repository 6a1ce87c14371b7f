// chi2_interval_half_width against curves whose one-sigma interval is known in closed form.
#include "analysis/chi2_interval.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using analysis::chi2_interval_half_width;

TEST(Chi2Interval, OfAParabolaIsItsSigma) {
  const auto parabola = [](double t) { return std::pow((t - 30.0) / 4.0, 2); };
  EXPECT_NEAR(chi2_interval_half_width(parabola, 30.0, 0.0, 60.0), 4.0, 1e-9);
}

// a minimum on a kink: chi2 = |theta - 30| / 5 reaches 1 at 25 and 35, where the curvature a
// few degrees either side (the former rule) gave a sigma of 2.3
TEST(Chi2Interval, OfAMinimumOnAKinkIsWhereTheCurveRisesByOne) {
  const auto kink = [](double t) { return std::abs(t - 30.0) / 5.0; };
  EXPECT_NEAR(chi2_interval_half_width(kink, 30.0, 0.0, 60.0), 5.0, 1e-9);
}

TEST(Chi2Interval, ASideThatNeverRisesEndsAtTheRangesEdge) {
  const auto one_sided = [](double t) { return t > 30.0 ? std::pow((t - 30.0) / 4.0, 2) : 0.0; };
  EXPECT_NEAR(chi2_interval_half_width(one_sided, 30.0, 0.0, 60.0), 0.5 * (34.0 - 0.0), 1e-9);
  EXPECT_TRUE(std::isinf(chi2_interval_half_width([](double) { return 0.0; }, 30.0, 0.0, 60.0)));
}

// a second, lower valley beyond the first crossing does not stretch the interval
TEST(Chi2Interval, TheFirstCrossingBoundsIt) {
  const auto two_valleys = [](double t) { return t < 45.0 ? std::pow((t - 30.0) / 2.0, 2) : std::pow(t - 50.0, 2); };
  EXPECT_NEAR(chi2_interval_half_width(two_valleys, 30.0, 0.0, 60.0), 2.0, 1e-9);
}

}  // namespace
