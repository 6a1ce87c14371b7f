// The exact skip of separated pairs (dem/separation_bound.h), particle pairs and
// particle-part pairs: a run with it must be bit-identical to a run that tests every pair at every step, and it must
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

// the floor of test::model_with_floor, no gravity, a small step (s)
Model weightless_floor() {
  Model m = test::model_with_floor();
  m.gravity_m_s2.setZero();
  m.dt_s = 2e-5;
  return m;
}

// The approach of one pair (a particle pair, or with `plate` a particle and a part), run
// with the skip and, from a copy, testing every pair at every step, until both have
// touched and 200 steps more: the step at which each touched first, and how many steps
// the skip had the pair armed. Every bit must agree at every step.
struct Approach {
  int touch_skip = -1, touch_full = -1, skipped_steps = 0;
};
Approach approach(const Model& m, State s, bool plate) {
  State full = s;
  const auto touching = [plate](const State& x) {
    const auto& c = plate ? x.work.part_contact : x.work.particle_contact;
    return c.size() == 1 && c[0].touching;
  };
  Approach r;
  for (int i = 0; i < 20000 && (r.touch_skip < 0 || r.touch_full < 0 || i < r.touch_full + 200); ++i) {
    r.skipped_steps += (plate ? armed_part_pairs(s) : armed_pairs(s)) > 0 ? 1 : 0;
    step(m, s);
    step_without_skip(m, full);
    EXPECT_EQ(state_hash(s), state_hash(full)) << "step " << i;
    EXPECT_EQ(plate ? s.neighbours.part_pairs.size() : s.neighbours.particle_pairs.size(), 1u) << "step " << i;
    if (::testing::Test::HasFailure()) break;
    if (r.touch_skip < 0 && touching(s)) r.touch_skip = i;
    if (r.touch_full < 0 && touching(full)) r.touch_full = i;
  }
  return r;
}

// the pair met (else the test proves nothing), at the same step with and without the skip,
// and the skip did happen while it approached
void expect_first_contact_at_the_same_step(const Approach& r) {
  ASSERT_GE(r.touch_full, 0) << "the bodies never met";
  EXPECT_EQ(r.touch_skip, r.touch_full);
  EXPECT_GT(r.skipped_steps, 10);
}

// A spinning particle falls towards the floor plate from 1.5 mm: the contact must start
// at the same step as when the pair is tested at every step, every bit the same.
TEST(SeparationSkip, ParticleApproachingAPlateIsDetectedAtTheSameStep) {
  const Model m = weightless_floor();
  State s;
  init_bodies(m, s);
  const double size = 0.012;  // m
  const double radius_m = m.shapes[4].shape.bounding_radius_m() * size;
  add_particle(m, s, 4, size, Pose{Vec3(0.01, 0, radius_m + 0.0015), Quat(Eigen::AngleAxisd(0.5, Vec3(1, 1, 0).normalized()))},
               Vec3(0, 0, -0.2));
  s.particles.angular_momentum_kg_m2_s[0] = s.particles.inertia_kg_m2[0].cwiseProduct(Vec3(3.0, 0, 10.0));  // rad/s
  expect_first_contact_at_the_same_step(approach(m, s, true));
}

// A spinning elongated particle drifts towards a tilted cube from a gap of
// 1.5 mm: the contact must start at the same step, and every bit must agree.
TEST(SeparationSkip, ApproachingPairIsDetectedAtTheSameStep) {
  const Model m = weightless_floor();
  State s;
  init_bodies(m, s);
  const double size = 0.012;  // m
  add_particle(m, s, 0, size, Pose{Vec3(0, 0, 0.05), Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 0).normalized()))});
  const double r0 = m.shapes[0].shape.bounding_radius_m() * size, r4 = m.shapes[4].shape.bounding_radius_m() * size;
  // the parallelepiped's bounding sphere 1.5 mm clear of the cube's, within the 2 mm skin
  add_particle(m, s, 4, size, Pose{Vec3(r0 + r4 + 0.0015, 0.001, 0.05), Quat::Identity()}, Vec3(-0.3, 0, 0));
  s.particles.angular_momentum_kg_m2_s[1] = s.particles.inertia_kg_m2[1].cwiseProduct(Vec3(0, 0, 20.0));  // rad/s
  expect_first_contact_at_the_same_step(approach(m, s, false));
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
