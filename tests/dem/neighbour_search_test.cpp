// The Verlet lists (dem/neighbour_search.h): no pair whose bounding spheres meet may be
// missing from them at any step, and they are rebuilt only when two particles' motions
// together could have used up the skin.
#include "dem/neighbour_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "dem/particles.h"
#include "dem/step.h"
#include "test_shapes.h"

namespace dem {
namespace {

// pairs (a < b) whose bounding spheres overlap, by brute force
std::set<std::pair<int, int>> touching_spheres(const Model& m, const State& s) {
  std::set<std::pair<int, int>> out;
  const auto& x = s.particles.position_m;
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = i + 1; j < x.size(); ++j)
      if ((x[i] - x[j]).norm() < particle_radius_m(m, s, i) + particle_radius_m(m, s, j))
        out.emplace(static_cast<int>(i), static_cast<int>(j));
  return out;
}

// the six prototypes in empty space: no gravity, no walls
Model free_space() {
  Model m;
  m.shapes = test::six_prototypes();
  m.gravity_m_s2.setZero();
  return m;
}

// a loose gas of particles on a jittered lattice (none touching at the start) with
// random velocities, some fast (no gravity, no walls)
State gas(const Model& m, int n, std::uint64_t seed) {
  State s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const Vec3 x = 0.04 * Vec3(i % 7, (i / 7) % 7, i / 49) + 0.002 * Vec3(u(rng), u(rng), u(rng));  // m
    const double speed = i % 10 == 0 ? 1.0 : 0.1;              // m/s: one in ten flies
    const Vec3 v = speed * Vec3(u(rng), u(rng), u(rng)).normalized();
    add_particle(m, s, i % 6, 0.014, Pose{x, Quat::UnitRandom()}, v);
  }
  return s;
}

TEST(NeighbourSearch, EveryPairWhoseSpheresMeetIsListedAtEveryStep) {
  Model m = free_space();
  m.dt_s = 2e-5;  // s: the fliers cross the skin in 100 steps and collide without blowing up
  State s = gas(m, 300, 3);
  int met = 0;
  for (int k = 0; k < 1500; ++k) {
    step(m, s);
    std::set<std::pair<int, int>> listed;
    for (const ParticlePair& p : s.neighbours.particle_pairs) listed.emplace(p.a, p.b);
    for (const auto& pair : touching_spheres(m, s)) {
      ++met;
      ASSERT_TRUE(listed.count(pair)) << "pair " << pair.first << "-" << pair.second << " missing at step " << k;
    }
  }
  EXPECT_GT(met, 100);  // the check saw pairs meet (particle-steps in contact range)
  EXPECT_GT(s.neighbours.builds, 5);
}

// Only two particles move, towards each other, from 1.6 skins apart: the lists must be
// rebuilt before their spheres meet, although neither has moved a whole skin by then.
TEST(NeighbourSearch, TwoApproachingParticlesAreListedInTime) {
  Model m = free_space();
  m.dt_s = 1e-5;
  State s;
  const double r = m.shapes[0].shape.bounding_radius_m() * 0.014;
  add_particle(m, s, 0, 0.014, Pose{Vec3(0, 0, 0), Quat::Identity()}, Vec3(0.1, 0, 0));
  add_particle(m, s, 0, 0.014, Pose{Vec3(2 * r + 1.6 * m.skin_m, 0, 0), Quat::Identity()}, Vec3(-0.1, 0, 0));
  step(m, s);
  ASSERT_TRUE(s.neighbours.particle_pairs.empty());  // more than the skin apart at the build
  int met_at = -1;
  for (int k = 0; k < 3000 && met_at < 0; ++k) {
    step(m, s);
    if ((s.particles.position_m[0] - s.particles.position_m[1]).norm() < 2 * r) met_at = k;
  }
  ASSERT_GE(met_at, 0);  // they did meet (after 1.6 skins at 0.2 m/s: ~1 600 steps)
  EXPECT_FALSE(s.neighbours.particle_pairs.empty()) << "not listed when they met, step " << met_at;
}

// One particle flies, the others rest: twice the largest displacement (the textbook test)
// would rebuild whenever the flier has gone half the skin; the two largest, once it has
// gone the whole skin.
TEST(NeighbourSearch, OneFlyingParticleRebuildsOncePerSkin) {
  Model m = free_space();
  State s;
  for (int i = 0; i < 20; ++i)
    add_particle(m, s, i % 6, 0.014, Pose{Vec3(0.05 * i, 0, 0), Quat::Identity()},
                 i == 0 ? Vec3(0, 0, 1.0) : Vec3::Zero());
  step(m, s);
  const std::int64_t b0 = s.neighbours.builds;
  const int steps = 1000;
  for (int k = 0; k < steps; ++k) step(m, s);
  // a rebuild once the flier has gone more than the skin: every ceil(skin / (v dt)) steps
  const double interval = std::ceil(m.skin_m / (1.0 * m.dt_s));
  const double rebuilds = static_cast<double>(s.neighbours.builds - b0);
  EXPECT_NEAR(rebuilds, std::floor(steps / interval), 1.0);  // 58; at half the skin it would be 111
}

}  // namespace
}  // namespace dem
