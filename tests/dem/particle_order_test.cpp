// The particles' order (dem/particle_order.h): a reordering renames particles and
// pairs and changes nothing else but round-off; the neighbour search keeps a large
// set in curve order; and a sorted run stays bit-identical on one and two threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>

#include "dem/particle_order.h"
#include "dem/particles.h"
#include "dem/random.h"
#include "dem/state_hash.h"
#include "dem/step.h"
#include "dem/time_step.h"
#include "test_shapes.h"

namespace dem {
namespace {

// a settled pour with rolling resistance, so that every part of the history is in use
test::Pour settled_pour() {
  test::Pour pour = test::lattice_pour(11);
  ContactParameters pp = pour.model.parameters(kParticleMaterial, kParticleMaterial);
  pp.rolling_resistance = 0.1;
  pour.model.set_parameters(kParticleMaterial, kParticleMaterial, pp);
  for (int i = 0; i < 3000; ++i) step(pour.model, pour.state);
  return pour;
}

double largest_force_N(const State& s) {
  double f = 0.0;
  for (const Vec3& x : s.particles.force_N) f = std::max(f, x.norm());
  return f;
}

// Steps the pour and a copy renamed by `order` side by side: particle k of the copy
// is particle order[k] of the pour, so its force and motion must be the same but for
// round-off. A mirrored pair is computed from the other side, and the overlap volume
// of a shallow overlap loses digits: measured, 1.5e-8 of the largest force at the
// first step, 1e-12 m after 20 steps. Tolerances 1e-6 of the largest force and 1e-10 m;
// a shear force left unmirrored misses by 4e-2 of it.

void expect_same_physics(const std::vector<int>& order, int expected_mirrored_at_least) {
  test::Pour pour = settled_pour();
  State renamed = pour.state;
  double shear = 0.0, rolling = 0.0;
  int mirrored = 0;
  for (const ParticlePair& p : pour.state.neighbours.particle_pairs) {
    shear = std::max(shear, p.history.shear_force_N.norm());
    rolling = std::max(rolling, p.history.rolling_torque_N_m.norm());
    const auto k_a = std::find(order.begin(), order.end(), p.a) - order.begin();
    const auto k_b = std::find(order.begin(), order.end(), p.b) - order.begin();
    mirrored += k_a > k_b ? 1 : 0;
  }
  ASSERT_GT(shear, 0.0) << "no shear history to carry: the test would prove little";
  ASSERT_GT(rolling, 0.0);
  ASSERT_GE(mirrored, expected_mirrored_at_least);
  reorder_particles(renamed, order);
  const double scale_N = largest_force_N(pour.state);
  for (int i = 0; i < 20; ++i) {
    step(pour.model, pour.state);
    step(pour.model, renamed);
    for (size_t k = 0; k < order.size(); ++k) {
      const size_t j = static_cast<size_t>(order[k]);
      ASSERT_NEAR((renamed.particles.force_N[k] - pour.state.particles.force_N[j]).norm(), 0.0, 1e-6 * scale_N)
          << "step " << i << ", particle " << k;
      ASSERT_NEAR((renamed.particles.torque_N_m[k] - pour.state.particles.torque_N_m[j]).norm(), 0.0,
                  1e-6 * scale_N * 0.01)
          << "step " << i << ", particle " << k;
      ASSERT_NEAR((renamed.particles.position_m[k] - pour.state.particles.position_m[j]).norm(), 0.0, 1e-10);
      ASSERT_EQ(renamed.particles.size_m[k], pour.state.particles.size_m[j]);
    }
  }
}

TEST(ParticleOrder, ReversingTheOrderMirrorsEveryPairAndKeepsThePhysics) {
  std::vector<int> reversed(48);
  std::iota(reversed.rbegin(), reversed.rend(), 0);
  expect_same_physics(reversed, 20);
}

TEST(ParticleOrder, AShuffleKeepsThePhysics) {
  std::vector<int> shuffled(48);
  std::iota(shuffled.begin(), shuffled.end(), 0);
  for (size_t i = shuffled.size() - 1; i > 0; --i)
    std::swap(shuffled[i], shuffled[static_cast<size_t>(random_uniform(5, 0, static_cast<std::uint64_t>(i)) * static_cast<double>(i + 1))]);
  expect_same_physics(shuffled, 5);
}

// particles on a lattice, numbered in a shuffled order, falling onto the floor
test::Pour shuffled_lattice(int count) {
  test::Pour p{test::model_with_floor(0.5), State{}};
  p.model.dt_s = 0.75 * critical_time_step_s(p.model, 0.010);
  init_bodies(p.model, p.state);
  std::vector<int> slot(static_cast<size_t>(count));
  std::iota(slot.begin(), slot.end(), 0);
  for (size_t i = slot.size() - 1; i > 0; --i)
    std::swap(slot[i], slot[static_cast<size_t>(random_uniform(9, 0, static_cast<std::uint64_t>(i)) * static_cast<double>(i + 1))]);
  for (int i = 0; i < count; ++i) {
    const int c = slot[static_cast<size_t>(i)];
    const Vec3 x(0.03 * (c % 20 - 9.5), 0.03 * ((c / 20) % 20 - 9.5), 0.02 + 0.03 * (c / 400));
    add_particle(p.model, p.state, i % 6, 0.010 + 0.004 * random_uniform(9, 1, static_cast<std::uint64_t>(i)),
                 Pose{x, Quat(Eigen::AngleAxisd(6.283 * random_uniform(9, 2, static_cast<std::uint64_t>(i)), Vec3(0.3, 0.2, 0.9).normalized()))});
  }
  return p;
}

// mean distance between particles k and k + 1 (m)
double mean_step_m(const State& s) {
  double sum = 0.0;
  for (size_t k = 0; k + 1 < s.particles.size(); ++k) sum += (s.particles.position_m[k + 1] - s.particles.position_m[k]).norm();
  return sum / static_cast<double>(s.particles.size() - 1);
}

TEST(ParticleOrder, TheNeighbourSearchKeepsALargeSetInCurveOrder) {
  test::Pour p = shuffled_lattice(static_cast<int>(kMinSortedParticles) + 200);
  const std::vector<int> before = curve_order(p.model, p.state);
  ASSERT_FALSE(std::is_sorted(before.begin(), before.end()));
  const double shuffled_m = mean_step_m(p.state);
  step(p.model, p.state);  // the first step builds the lists
  const std::vector<int> after = curve_order(p.model, p.state);
  std::vector<int> identity(after.size());
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(after, identity);
  // a lattice of 30 mm: in curve order most steps are one pitch
  EXPECT_LT(mean_step_m(p.state), 0.25 * shuffled_m);
  EXPECT_LT(mean_step_m(p.state), 0.05);
}

std::uint64_t sorted_run_hash(int threads) {
  omp_set_num_threads(threads);
  test::Pour p = shuffled_lattice(static_cast<int>(kMinSortedParticles) + 200);
  int sorts = 0;  // steps that renumbered the particles (sizes travel with them)
  for (int i = 0; i < 1500; ++i) {
    const std::vector<double> sizes = p.state.particles.size_m;
    step(p.model, p.state);
    sorts += p.state.particles.size_m != sizes ? 1 : 0;
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GE(sorts, 2);  // the first build's sort and at least one while the particles fall and touch
  return state_hash(p.state);
}

TEST(ParticleOrder, ASortedRunIsBitIdenticalOnOneAndTwoThreads) {
  EXPECT_EQ(sorted_run_hash(1), sorted_run_hash(2));
}

}  // namespace
}  // namespace dem
