// Many-particle checks: a pour settles, nothing escapes, and the result is
// bit-identical for any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include "dem/particles.h"
#include "dem/random.h"
#include "dem/state_hash.h"
#include "dem/step.h"
#include "dem/time_step.h"
#include "test_shapes.h"

namespace dem {
namespace {

constexpr double kHalf = 0.1;  // box half width (m)

Model box_model() {
  Model m = test::model_with_floor(kHalf + 0.05);
  const double wall_h = 0.25;
  for (int side = 0; side < 4; ++side) {
    const Vec3 half = side < 2 ? Vec3(0.025, kHalf + 0.05, wall_h) : Vec3(kHalf + 0.05, 0.025, wall_h);
    const double sign = side % 2 ? 1.0 : -1.0;
    const Vec3 centre = side < 2 ? Vec3(sign * (kHalf + 0.025), 0, wall_h) : Vec3(0, sign * (kHalf + 0.025), wall_h);
    m.bodies[0].parts.push_back({"wall", test::box(half).transformed(Mat3::Identity(), centre, 1.0), 1});
  }
  m.dt_s = 0.75 * critical_time_step_s(m, 0.010);
  m.domain_min_m = Vec3(-1, -1, -0.1);
  m.domain_max_m = Vec3(1, 1, 1);
  return m;
}

State poured(const Model& m, int count, std::uint64_t seed) {
  State s;
  init_bodies(m, s);
  // sizes 10-14 mm: the largest bounding radius (a 14 mm tetrahedron) is 17.5 mm, so a
  // lattice pitch of 36 mm starts every pair apart
  const double pitch = 0.036;  // m
  const int per_row = static_cast<int>(2 * kHalf / pitch);
  for (int i = 0; i < count; ++i) {
    const int ix = i % per_row, iy = (i / per_row) % per_row, iz = i / (per_row * per_row);
    const Vec3 jitter(random_uniform(seed, 1, i) - 0.5, random_uniform(seed, 2, i) - 0.5, random_uniform(seed, 3, i) - 0.5);
    const Vec3 x(-kHalf + pitch * (ix + 0.5), -kHalf + pitch * (iy + 0.5), 0.02 + pitch * iz);
    const Quat q = Quat(Eigen::AngleAxisd(6.283 * random_uniform(seed, 4, i), Vec3(jitter + Vec3(0.3, 0.2, 0.1)).normalized()));
    add_particle(m, s, i % 6, 0.010 + 0.004 * random_uniform(seed, 5, i), Pose{x + 0.0005 * jitter, q});
  }
  return s;
}

TEST(Pour, FiveHundredParticlesSettleInABox) {
  const Model m = box_model();
  State s = poured(m, 500, 1);
  double ke = 0.0, weight_J = 0.0;
  for (int i = 0; i < static_cast<int>(1.2 / m.dt_s); ++i) step(m, s);
  for (size_t i = 0; i < s.particles.size(); ++i) {
    ke += 0.5 * s.particles.mass_kg[i] * s.particles.velocity_m_s[i].squaredNorm();
    weight_J += s.particles.mass_kg[i] * 9.81 * 0.01;  // weight times a particle size
    const Vec3& x = s.particles.position_m[i];
    EXPECT_LT(std::abs(x.x()), kHalf) << i;
    EXPECT_LT(std::abs(x.y()), kHalf) << i;
    EXPECT_GT(x.z(), 0.0) << i;
  }
  // at rest: the kinetic energy is a tiny fraction of lifting every particle by its size
  EXPECT_LT(ke, 1e-3 * weight_J);
  // and the floor carries the weight of the bed
  double weight_N = 0.0;
  for (double mass : s.particles.mass_kg) weight_N += mass * 9.81;
  EXPECT_NEAR(-s.bodies[0].force_N.z(), weight_N, 0.02 * weight_N);
}

std::uint64_t run_hash(int threads, std::uint64_t seed) {
  omp_set_num_threads(threads);
  const Model m = box_model();
  State s = poured(m, 200, seed);
  for (int i = 0; i < 600; ++i) step(m, s);
  omp_set_num_threads(omp_get_num_procs());
  return state_hash(s);
}

TEST(Determinism, StateHashIsIdenticalForOneAndTwoThreads) {
  const std::uint64_t one = run_hash(1, 3);
  EXPECT_EQ(one, run_hash(2, 3));
  EXPECT_EQ(one, run_hash(1, 3));
  EXPECT_NE(one, run_hash(1, 4));  // the hash does see a different pour
}

}  // namespace
}  // namespace dem
