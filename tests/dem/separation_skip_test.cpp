// The exact skip of separated pairs (dem/separation_bound.h), particle pairs and (since
// session 16) particle-part pairs: a run with it must
// be bit-identical to a run that tests every pair at every step, and it must
// actually skip. Clearing the thresholds before a step makes that step test
// every pair, which is the run without the skip.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/particles.h"
#include "dem/random.h"
#include "dem/separation_bound.h"
#include "dem/state_hash.h"
#include "dem/step.h"
#include "dem/time_step.h"
#include "test_shapes.h"

namespace dem {
namespace {

void step_without_skip(const Model& m, State& s) {
  s.work.pair_clear_until.clear();
  s.work.part_pair_clear_until.clear();
  step(m, s);
}

// pairs the next step will not test
int armed_pairs(const State& s) {
  int n = 0;
  const auto& pairs = s.neighbours.particle_pairs;
  for (size_t k = 0; k < pairs.size() && k < s.work.pair_clear_until.size(); ++k)
    if (s.work.travel[static_cast<size_t>(pairs[k].a)] + s.work.travel[static_cast<size_t>(pairs[k].b)] <
        s.work.pair_clear_until[k])
      ++n;
  return n;
}

// particle-part pairs the next step will not test
int armed_part_pairs(const State& s) {
  int n = 0;
  const auto& pairs = s.neighbours.part_pairs;
  for (size_t k = 0; k < pairs.size() && k < s.work.part_pair_clear_until.size(); ++k) {
    const size_t q = static_cast<size_t>(s.work.part_begin[static_cast<size_t>(pairs[k].body)] + pairs[k].part);
    if (s.work.travel[static_cast<size_t>(pairs[k].particle)] + s.work.part_travel[q] < s.work.part_pair_clear_until[k])
      ++n;
  }
  return n;
}

// A spinning particle falls towards the floor plate from 1.5 mm: the contact must start
// at the same step as when the pair is tested at every step, every bit the same.
TEST(SeparationSkip, ParticleApproachingAPlateIsDetectedAtTheSameStep) {
  Model m = test::model_with_floor();
  m.gravity_m_s2.setZero();
  m.dt_s = 2e-5;
  State s;
  init_bodies(m, s);
  const double size = 0.012;  // m
  const double r = m.shapes[4].shape.bounding_radius_m() * size;
  add_particle(m, s, 4, size, Pose{Vec3(0.01, 0, r + 0.0015), Quat(Eigen::AngleAxisd(0.5, Vec3(1, 1, 0).normalized()))},
               Vec3(0, 0, -0.2));
  s.particles.angular_momentum_kg_m2_s[0] = s.particles.inertia_kg_m2[0].cwiseProduct(Vec3(3.0, 0, 10.0));  // rad/s
  State full = s;
  int touch_skip = -1, touch_full = -1, skipped_steps = 0;
  for (int i = 0; i < 20000 && (touch_skip < 0 || touch_full < 0 || i < touch_full + 200); ++i) {
    skipped_steps += armed_part_pairs(s) > 0 ? 1 : 0;
    step(m, s);
    step_without_skip(m, full);
    ASSERT_EQ(state_hash(s), state_hash(full)) << "step " << i;
    ASSERT_EQ(s.neighbours.part_pairs.size(), 1u);
    if (touch_skip < 0 && s.work.part_contact[0].touching) touch_skip = i;
    if (touch_full < 0 && full.work.part_contact[0].touching) touch_full = i;
  }
  ASSERT_GE(touch_full, 0) << "the particle never met the plate: the test would prove nothing";
  EXPECT_EQ(touch_skip, touch_full);
  EXPECT_GT(skipped_steps, 10);  // the skip did happen while the particle fell
}

// A spinning elongated particle drifts towards a tilted cube from a gap of
// 1.5 mm: the contact must start at the same step, and every bit must agree.
TEST(SeparationSkip, ApproachingPairIsDetectedAtTheSameStep) {
  Model m = test::model_with_floor();
  m.gravity_m_s2.setZero();
  m.dt_s = 2e-5;
  State s;
  init_bodies(m, s);
  const double size = 0.012;  // m
  add_particle(m, s, 0, size, Pose{Vec3(0, 0, 0.05), Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 0).normalized()))});
  const double r0 = m.shapes[0].shape.bounding_radius_m() * size, r4 = m.shapes[4].shape.bounding_radius_m() * size;
  // the parallelepiped's bounding sphere 1.5 mm clear of the cube's, within the 2 mm skin
  add_particle(m, s, 4, size, Pose{Vec3(r0 + r4 + 0.0015, 0.001, 0.05), Quat::Identity()}, Vec3(-0.3, 0, 0));
  s.particles.angular_momentum_kg_m2_s[1] = s.particles.inertia_kg_m2[1].cwiseProduct(Vec3(0, 0, 20.0));  // rad/s
  State full = s;
  int touch_skip = -1, touch_full = -1, skipped_steps = 0;
  for (int i = 0; i < 20000 && (touch_skip < 0 || touch_full < 0 || i < touch_full + 200); ++i) {
    skipped_steps += armed_pairs(s) > 0 ? 1 : 0;
    step(m, s);
    step_without_skip(m, full);
    ASSERT_EQ(state_hash(s), state_hash(full)) << "step " << i;
    ASSERT_EQ(s.neighbours.particle_pairs.size(), 1u);
    if (touch_skip < 0 && s.work.particle_contact[0].touching) touch_skip = i;
    if (touch_full < 0 && full.work.particle_contact[0].touching) touch_full = i;
  }
  ASSERT_GE(touch_full, 0) << "the particles never met: the test would prove nothing";
  EXPECT_EQ(touch_skip, touch_full);
  EXPECT_GT(skipped_steps, 10);  // the skip did happen while the pair approached
}

// A small pour: particles fall from a lattice, meet, bounce and rest. Every pair
// goes from apart to touching and back many times.
TEST(SeparationSkip, PourIsBitIdenticalToTestingEveryPair) {
  test::Pour pour = test::lattice_pour(7);
  const Model& m = pour.model;
  State& s = pour.state;
  State full = s;
  long skipped = 0, skipped_parts = 0, touching = 0;
  for (int i = 0; i < 3000; ++i) {
    skipped += armed_pairs(s);
    skipped_parts += armed_part_pairs(s);
    step(m, s);
    step_without_skip(m, full);
    if (i % 100 == 99) {
      ASSERT_EQ(state_hash(s), state_hash(full)) << "step " << i;
    }
    for (const ContactGeometry& g : s.work.particle_contact) touching += g.touching ? 1 : 0;
  }
  EXPECT_EQ(state_hash(s), state_hash(full));
  EXPECT_GT(touching, 1000);   // the pour made contacts
  EXPECT_GT(skipped, 10000);   // and skipped many separated pairs
  EXPECT_GT(skipped_parts, 1000);  // and particle-floor pairs
}

TEST(SeparationSkip, OdometerUnitsAreConservative) {
  EXPECT_GE(travel_units(0.0), 1);
  EXPECT_GE(static_cast<double>(travel_units(1e-6)) * kTravelUnit_m, 1e-6);
  EXPECT_GE(static_cast<double>(travel_units(NAN)) * kTravelUnit_m, 1e3);
  // the clearance is rounded down and loses a margin
  EXPECT_LE(static_cast<double>(clearance_units(1e-3, 1.0)) * kTravelUnit_m, 1e-3);
  EXPECT_GT(static_cast<double>(clearance_units(1e-3, 1.0)) * kTravelUnit_m, 0.999e-3);
  EXPECT_LE(clearance_units(1e-13, 1.0), 0);  // below the round-off margin: no skip
  EXPECT_LE(clearance_units(-1e-3, 1.0), 0);
  EXPECT_LE(clearance_units(NAN, 1.0), 0);
}

}  // namespace
}  // namespace dem
