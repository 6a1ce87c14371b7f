// The search of calibrate-repose against slope laws whose answer is known exactly.
#include "app/repose_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

// a heap of cohesionless grains stands near its friction angle less a few degrees
double smooth_law(double phi_deg) { return phi_deg - 4.0; }

TEST(ReposeCalibration, FindsTheFrictionOfASmoothLawWithinTheTolerance) {
  app::ReposeSearch s;
  s.target_deg = 31.0;
  s.tolerance_deg = 0.25;
  s.start_deg = 35.0;  // gives 31: already there
  app::ReposeCalibration c = app::calibrate_repose(s, smooth_law);
  EXPECT_TRUE(c.converged);
  EXPECT_EQ(c.trials.size(), 1u);
  s.start_deg = 25.0;  // too flat: the search must go up and come back
  c = app::calibrate_repose(s, smooth_law);
  ASSERT_TRUE(c.converged) << c.message;
  EXPECT_NEAR(c.friction_deg, 35.0, 0.25);
  EXPECT_LE(c.trials.size(), 4u);
}

TEST(ReposeCalibration, ConvergesOnACurvedNoisyLawAndRecordsEveryTrial) {
  // slope saturating with phi, with a deterministic +-0.3 deg "realisation" wobble
  const auto law = [](double phi) {
    return 40.0 * (1.0 - std::exp(-phi / 25.0)) + 0.3 * std::sin(7.0 * phi);
  };
  app::ReposeSearch s;
  s.target_deg = 28.0;
  s.tolerance_deg = 0.5;
  const app::ReposeCalibration c = app::calibrate_repose(s, law);
  ASSERT_TRUE(c.converged) << c.message;
  EXPECT_NEAR(law(c.friction_deg), 28.0, 0.5);
  for (const app::ReposeTrial& t : c.trials) EXPECT_EQ(t.slope_deg, law(t.friction_deg));
}

TEST(ReposeCalibration, SaysWhenTheTargetCannotBeReached) {
  app::ReposeSearch s;
  s.target_deg = 80.0;  // no friction in [5, 60] makes a heap that steep
  const app::ReposeCalibration c = app::calibrate_repose(s, smooth_law);
  EXPECT_FALSE(c.converged);
  EXPECT_NEAR(c.friction_deg, 60.0, 1e-12);  // the closest it got
  EXPECT_FALSE(c.message.empty());
}

}  // namespace
