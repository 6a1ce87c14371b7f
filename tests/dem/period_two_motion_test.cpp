// The period-two detector: a velocity or spin turned round within a step counts, real
// motion (a fall, a free spin, a grain at rest) does not.
#include <gtest/gtest.h>

#include "dem/particles.h"
#include "dem/period_two_motion.h"
#include "dem/step.h"
#include "test_shapes.h"

namespace dem {
namespace {

State three_grains(const Model& m) {
  State s;
  init_bodies(m, s);
  for (int i = 0; i < 3; ++i) add_particle(m, s, i, 0.012, Pose{Vec3(0.05 * i, 0.0, 0.3), Quat::Identity()});
  return s;
}

TEST(PeriodTwoMotion, CountsAReversedVelocityAndAReversedSpin) {
  const Model m = test::model_with_floor();
  State before = three_grains(m);
  before.particles.velocity_m_s[0] = Vec3(0.03, -0.01, 0.02);
  before.particles.angular_momentum_kg_m2_s[1] = Vec3(0.0, 0.0, 4.0 * before.particles.inertia_kg_m2[1].z());
  before.particles.velocity_m_s[2] = Vec3(0.0, 0.0, -0.02);
  State after = before;
  after.particles.velocity_m_s[0] *= -0.9;           // turned round: counted
  after.particles.angular_momentum_kg_m2_s[1] *= -1;  // 4 rad/s x 6 mm = 24 mm/s, turned round: counted
  after.particles.velocity_m_s[2] = Vec3(0.02, 0.0, -0.02);  // 90 degrees: not counted
  const PeriodTwoMotion p = period_two_motion(before, after);
  EXPECT_EQ(p.grains, 2);
  EXPECT_EQ(p.translating, 1);
  EXPECT_EQ(p.rotating, 1);
  EXPECT_GT(p.energy_share, 0.0);
  EXPECT_LT(p.energy_share, 1.0);
}

TEST(PeriodTwoMotion, IgnoresReversalsSlowerThanTheThreshold) {
  const Model m = test::model_with_floor();
  State before = three_grains(m);
  before.particles.velocity_m_s[0] = Vec3(0.004, 0.0, 0.0);  // under 5 mm/s
  State after = before;
  after.particles.velocity_m_s[0] *= -1;
  EXPECT_EQ(period_two_motion(before, after).grains, 0);
  EXPECT_EQ(period_two_motion(before, after, 0.001).grains, 1);
}

TEST(PeriodTwoMotion, AFallingSpinningGrainIsNotCounted) {
  Model m = test::model_with_floor();
  m.dt_s = 1e-4;  // s
  State s = three_grains(m);
  for (size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.velocity_m_s[i] = Vec3(0.1, 0.0, -0.5);
    s.particles.angular_momentum_kg_m2_s[i] = Vec3(1.0, 2.0, 3.0) * s.particles.inertia_kg_m2[i].x();
  }
  step(m, s);
  const State before = s;
  step(m, s);
  const PeriodTwoMotion p = period_two_motion(before, s);
  EXPECT_EQ(p.grains, 0);
  EXPECT_GT(p.kinetic_energy_J_kg, 0.1);  // 0.5 (0.1^2 + 0.5^2) = 0.13 J/kg of translation alone
}

TEST(PeriodTwoMotion, RefusesStatesOfDifferentParticles) {
  const Model m = test::model_with_floor();
  const State a = three_grains(m);
  State b = a;
  add_particle(m, b, 0, 0.012, Pose{Vec3(0.0, 0.1, 0.3), Quat::Identity()});
  EXPECT_THROW(period_two_motion(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace dem
