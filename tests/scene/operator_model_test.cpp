#include "scene/operator_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using scene::OperatorModel;
using scene::OperatorPhase;
using scene::OperatorSettings;

// A synthetic pile: the horizontal force grows linearly once the bucket passes x = 0,
// and vanishes again when the bucket has lifted clear of it.
struct RampPile {
  double stiffness_N_m = 2000.0;
  double clear_height_m = 0.10;
  double force_N(const scene::PlanarPose& p, double start_z_m) const {
    if (p.z_m - start_z_m > clear_height_m) return 0.0;
    return p.x_m > 0.0 ? stiffness_N_m * p.x_m : 0.0;
  }
};

// the curl's hinge in the world (the bucket turns about it; OperatorSettings::pivot_*)
struct Point {
  double x_m, z_m;
};
Point hinge(const scene::PlanarPose& p, const OperatorSettings& s) {
  const double c = std::cos(p.pitch_rad), sn = std::sin(p.pitch_rad);
  return {p.x_m + s.pivot_x_m * c - s.pivot_z_m * sn, p.z_m + s.pivot_x_m * sn + s.pivot_z_m * c};
}

TEST(OperatorModel, SwitchesAtTheForceLimitOnARamp) {
  OperatorSettings s;
  s.push_speed_m_s = 0.05;
  s.force_limit_N = 200.0;
  const scene::PlanarPose start{-0.2, 0.04, 0.0};
  OperatorModel op(s, start);
  const RampPile pile;
  const double dt_s = 1e-3;
  for (int i = 0; i < 20000 && op.phase() == OperatorPhase::Push; ++i) {
    const auto cmd = op.step(dt_s, pile.force_N(op.pose(), start.z_m));
    if (cmd.phase == OperatorPhase::Push) {
      EXPECT_EQ(cmd.pose.z_m, start.z_m);  // the push is horizontal
    }
  }
  ASSERT_EQ(op.switches().size(), 1u);
  const auto& sw = op.switches()[0];
  EXPECT_EQ(sw.from, OperatorPhase::Push);
  EXPECT_EQ(sw.to, OperatorPhase::RotateLift);
  // force 200 N at x = 0.1 m: 0.3 m from the start at 0.05 m/s is t = 6 s (to within a step)
  EXPECT_NEAR(sw.time_s, 6.0, 1.5 * dt_s);
  EXPECT_NEAR(op.pose().x_m, 0.1, 2 * s.push_speed_m_s * dt_s);
  EXPECT_NE(sw.reason.find("200 N"), std::string::npos);
}

TEST(OperatorModel, RotatesAndLiftsAtTheSetRatesThenHoldsAfterSeparation) {
  OperatorSettings s;
  s.rotate_rate_rad_s = 0.2;
  s.lift_speed_m_s = 0.03;
  s.separation_time_s = 0.5;
  const scene::PlanarPose start{-0.2, 0.04, 0.0};
  OperatorModel op(s, start);
  const RampPile pile;
  const double dt_s = 1e-3;
  while (op.phase() == OperatorPhase::Push) op.step(dt_s, pile.force_N(op.pose(), start.z_m));
  const scene::PlanarPose at_switch = op.pose();
  const Point hinge_at_switch = hinge(at_switch, s);
  const double switch_time_s = op.time_s();
  // one second of rotate+lift, still touching the pile: the hinge rises straight up at
  // the lift speed while the bucket turns about it at the rotate rate
  for (int i = 0; i < 1000; ++i) {
    const scene::PlanarPose before = op.pose();
    const auto cmd = op.step(dt_s, pile.force_N(op.pose(), start.z_m));
    EXPECT_EQ(cmd.phase, OperatorPhase::RotateLift);
    EXPECT_NEAR(cmd.velocity.pitch_rate_rad_s, 0.2, 1e-9);
    EXPECT_NEAR(cmd.velocity.vx_m_s, (cmd.pose.x_m - before.x_m) / dt_s, 1e-9);  // the step's own motion
    EXPECT_NEAR(cmd.velocity.vz_m_s, (cmd.pose.z_m - before.z_m) / dt_s, 1e-9);
  }
  EXPECT_NEAR(hinge(op.pose(), s).z_m - hinge_at_switch.z_m, 0.03, 1e-12);
  EXPECT_NEAR(hinge(op.pose(), s).x_m, hinge_at_switch.x_m, 1e-12);
  EXPECT_NEAR(op.pose().pitch_rad - at_switch.pitch_rad, 0.2, 1e-12);
  EXPECT_GT(op.pose().z_m - at_switch.z_m, 0.03);  // the cutting edge rises faster: it swings up
  // separated 0.5 s after the bucket came clear of the ramp
  double clear_since_s = -1.0;
  while (op.phase() == OperatorPhase::RotateLift && op.time_s() < 100.0) {
    const double f = pile.force_N(op.pose(), start.z_m);
    if (f == 0.0 && clear_since_s < 0.0) clear_since_s = op.time_s();
    op.step(dt_s, f);
  }
  ASSERT_GT(clear_since_s, switch_time_s);
  ASSERT_EQ(op.switches().size(), 2u);
  EXPECT_EQ(op.switches()[1].to, OperatorPhase::Hold);
  EXPECT_NEAR(op.switches()[1].time_s, clear_since_s + 0.5, 3 * dt_s);
  // holding: the pose stays whatever the force does now
  const scene::PlanarPose held = op.pose();
  for (int i = 0; i < 100; ++i) {
    const auto cmd = op.step(dt_s, i % 2 ? 500.0 : 0.0);
    EXPECT_EQ(cmd.phase, OperatorPhase::Hold);
    EXPECT_EQ(cmd.pose.x_m, held.x_m);
    EXPECT_EQ(cmd.pose.z_m, held.z_m);
    EXPECT_EQ(cmd.pose.pitch_rad, held.pitch_rad);
  }
  EXPECT_EQ(op.switches().size(), 2u);
}

// The crowd: during the curl the hinge advances at crowd_speed while the horizontal force is
// under the limit, and stands still in a step that starts at or over it
TEST(OperatorModel, CrowdsIntoThePileWhileTheForceIsUnderTheLimit) {
  OperatorSettings s;
  s.crowd_speed_m_s = 0.02;
  const scene::PlanarPose start{-0.2, 0.04, 0.0};
  OperatorModel op(s, start);
  const double dt_s = 1e-3;
  op.step(dt_s, s.force_limit_N);  // the limit at once: rotate+lift from the first step
  ASSERT_EQ(op.phase(), OperatorPhase::RotateLift);
  const double hinge_x0 = hinge(op.pose(), s).x_m;
  for (int i = 0; i < 500; ++i) op.step(dt_s, 0.5 * s.force_limit_N);
  EXPECT_NEAR(hinge(op.pose(), s).x_m - hinge_x0, 0.02 * 0.5, 1e-12);
  const double hinge_x1 = hinge(op.pose(), s).x_m;
  for (int i = 0; i < 500; ++i) op.step(dt_s, s.force_limit_N);
  EXPECT_NEAR(hinge(op.pose(), s).x_m, hinge_x1, 1e-12);
}

TEST(OperatorModel, ForceSpikeDuringLiftRestartsTheSeparationClock) {
  OperatorSettings s;
  s.force_limit_N = 10.0;
  s.separation_time_s = 0.5;
  OperatorModel op(s, {});
  op.step(0.01, 20.0);  // switch at once
  ASSERT_EQ(op.phase(), OperatorPhase::RotateLift);
  for (int i = 0; i < 40; ++i) op.step(0.01, 0.0);  // 0.4 s quiet
  op.step(0.01, 50.0);                                // a particle catches
  for (int i = 0; i < 40; ++i) op.step(0.01, 0.0);   // 0.4 s quiet again: not yet
  EXPECT_EQ(op.phase(), OperatorPhase::RotateLift);
  for (int i = 0; i < 12; ++i) op.step(0.01, 0.0);
  EXPECT_EQ(op.phase(), OperatorPhase::Hold);
}

TEST(OperatorModel, PitchStopsAtItsLimitAndLiftLimitHolds) {
  OperatorSettings s;
  s.force_limit_N = 10.0;
  s.rotate_rate_rad_s = 1.0;
  s.max_pitch_rad = 0.5;
  s.lift_speed_m_s = 0.1;
  s.max_lift_m = 0.2;
  s.separation_time_s = 1e9;  // never separated: the lift limit ends the motion
  OperatorModel op(s, {0.0, 0.05, 0.0});
  op.step(0.01, 20.0);
  for (int i = 0; i < 400 && op.phase() != OperatorPhase::Hold; ++i) op.step(0.01, 0.0);
  EXPECT_EQ(op.phase(), OperatorPhase::Hold);
  EXPECT_NEAR(op.pose().pitch_rad, 0.5, 1e-12);
  EXPECT_NEAR(hinge(op.pose(), s).z_m, 0.05 + s.pivot_z_m + 0.2, 1e-12);  // the hinge rose by max_lift
  EXPECT_NEAR(hinge(op.pose(), s).x_m, s.pivot_x_m, 1e-12);
  EXPECT_NEAR(op.switches().back().time_s, 2.01, 0.011);
}

TEST(OperatorModel, PushDistanceLimitEndsAPushThatMeetsNoSoil) {
  OperatorSettings s;
  s.max_push_distance_m = 0.1;
  s.push_speed_m_s = 0.1;
  OperatorModel op(s, {});
  for (int i = 0; i < 200 && op.phase() == OperatorPhase::Push; ++i) op.step(0.01, 0.0);
  ASSERT_EQ(op.switches().size(), 1u);
  EXPECT_NEAR(op.switches()[0].time_s, 1.0, 0.011);
  EXPECT_NE(op.switches()[0].reason.find("distance"), std::string::npos);
}

}  // namespace
