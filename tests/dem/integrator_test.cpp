#include "dem/integrator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dem/particles.h"
#include "dem/step.h"
#include "test_shapes.h"

namespace dem {
namespace {

double rotational_energy_J(const Quat& q, const Vec3& l_world, const Vec3& inertia) {
  const Vec3 pi = q.conjugate() * l_world;
  return 0.5 * (pi.array().square() / inertia.array()).sum();
}

TEST(Integrator, FreeFallMatchesTheAnalyticSolution) {
  Model m;
  m.shapes = test::six_prototypes();
  State s;
  add_particle(m, s, 0, 0.014, Pose{Vec3(0, 0, 1.0), Quat::Identity()}, Vec3(0.3, 0, 0));
  const int steps = 5000;
  for (int i = 0; i < steps; ++i) step(m, s);
  const double t = steps * m.dt_s, g = 9.81;
  EXPECT_NEAR(s.particles.velocity_m_s[0].z(), -g * t, 1e-12);
  EXPECT_NEAR(s.particles.position_m[0].x(), 0.3 * t, 1e-12);
  // leapfrog's velocity lives half a step ahead: the position error is g dt t / 2 exactly
  const double z_exact = 1.0 - 0.5 * g * t * t;
  EXPECT_NEAR(s.particles.position_m[0].z() - z_exact, -0.5 * g * m.dt_s * t, 1e-10);
}

struct TopRun {
  double worst_energy_error = 0.0, drift = 0.0;
  double min_pi_axis = 1e300;  // smallest body momentum along the spin axis, relative to |L|
};

TopRun spin_top(int axis, int steps) {
  const Vec3 inertia(1.0e-6, 2.0e-6, 3.0e-6);  // kg m^2: a clearly asymmetric body
  Vec3 omega = Vec3::Constant(1e-3 / 1.216e-4 * 0.01);
  omega[axis] = 1e-3 / 1.216e-4;  // omega dt = 1e-3 about the chosen axis, small perturbation about the others
  const Vec3 l = inertia.cwiseProduct(omega);
  Quat q = Quat::Identity();
  const double e0 = rotational_energy_J(q, l, inertia);
  TopRun r;
  double early = 0.0, late = 0.0;
  const int window = steps / 10;
  for (int i = 0; i < steps; ++i) {
    rotate_free_body(q, l, inertia, 1.216e-4);
    const double rel = rotational_energy_J(q, l, inertia) / e0 - 1.0;
    r.worst_energy_error = std::max(r.worst_energy_error, std::abs(rel));
    if (i < window) early += rel / window;
    if (i >= steps - window) late += rel / window;
    r.min_pi_axis = std::min(r.min_pi_axis, (q.conjugate() * l)[axis] / l.norm());
  }
  r.drift = std::abs(late - early);
  return r;
}

TEST(Integrator, FreeAsymmetricTopConservesEnergyWithoutDrift) {
  for (int axis = 0; axis < 3; ++axis) {
    const TopRun r = spin_top(axis, 100000);
    EXPECT_LT(r.worst_energy_error, 1e-5) << "axis " << axis;
    EXPECT_LT(r.drift, 1e-7) << "axis " << axis;
  }
}

TEST(Integrator, IntermediateAxisIsUnstableTheOthersAreNot) {
  // spin about the middle axis flips over (the tennis-racket effect); the others stay put
  EXPECT_LT(spin_top(1, 100000).min_pi_axis, -0.9);
  EXPECT_GT(spin_top(0, 100000).min_pi_axis, 0.99);
  EXPECT_GT(spin_top(2, 100000).min_pi_axis, 0.99);
}

TEST(Integrator, AngularMomentumIsConservedThroughStep) {
  Model m;
  m.shapes = test::six_prototypes();
  m.gravity_m_s2.setZero();
  State s;
  add_particle(m, s, 4, 0.014, Pose{}, Vec3::Zero());
  s.particles.angular_momentum_kg_m2_s[0] = Vec3(1e-6, -2e-6, 3e-6);
  const Vec3 l0 = s.particles.angular_momentum_kg_m2_s[0];
  for (int i = 0; i < 1000; ++i) step(m, s);
  EXPECT_EQ(s.particles.angular_momentum_kg_m2_s[0], l0);
  EXPECT_NEAR(s.particles.orientation[0].norm(), 1.0, 1e-14);
}

// integrate_particles turns the particles several at a time (their chains overlap in the
// core) and the remainder one by one: every particle must come out as rotate_free_body
// alone turns it, to the bit, whichever group it falls in (19: two groups of 8 and 3 left)
TEST(Integrator, ParticlesTurnedInGroupsMatchTheFreeBodyOneByOne) {
  Model m;
  m.shapes = test::six_prototypes();
  m.gravity_m_s2.setZero();
  State s;
  const int n = 19;
  for (int i = 0; i < n; ++i) {
    const Vec3 axis = Vec3(1.0, 0.3 * i, -0.2 * i).normalized();
    add_particle(m, s, i % 6, 0.010 + 0.0005 * i, Pose{Vec3(0.05 * i, 0, 0), Quat(Eigen::AngleAxisd(0.4 * i, axis))},
                 Vec3::Zero());
    // omega dt from 1e-4 to past the small-angle polynomial's range (1/32 rad a half step)
    s.particles.angular_momentum_kg_m2_s[static_cast<size_t>(i)] =
        s.particles.inertia_kg_m2[static_cast<size_t>(i)].cwiseProduct(Vec3(1.0, -0.7, 0.4)) * (0.8 + 60.0 * i * i) /
        m.dt_s * 1e-4;
  }
  std::vector<Quat> expected = s.particles.orientation;
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    rotate_free_body(expected[k], s.particles.angular_momentum_kg_m2_s[k], s.particles.inertia_kg_m2[k], m.dt_s);
  }
  integrate_particles(m, s);
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    EXPECT_EQ(s.particles.orientation[k].coeffs(), expected[k].coeffs()) << "particle " << i;
  }
}

TEST(Integrator, GlobalDampingOpposesMotion) {
  Model m;
  m.shapes = test::six_prototypes();
  m.global_damping = 0.5;
  State s;
  add_particle(m, s, 0, 0.014, Pose{}, Vec3::Zero());
  for (int i = 0; i < 100; ++i) step(m, s);
  // falling: gravity reduced by half when moving down
  EXPECT_NEAR(s.particles.velocity_m_s[0].z(), -9.81 * 0.5 * (100 * m.dt_s), 9.81 * m.dt_s);
}

TEST(Health, AKineticEnergyJumpIsReported) {
  Model m;
  m.shapes = test::six_prototypes();
  State s;
  for (int i = 0; i < 100; ++i) add_particle(m, s, i % 6, 0.014, Pose{Vec3(0.02 * i, 0, 0), Quat::Identity()});
  for (auto& v : s.particles.velocity_m_s) v = Vec3(0, 0, -0.1);
  EXPECT_NO_THROW(check_health(m, s));
  for (auto& v : s.particles.velocity_m_s) v = Vec3(0, 0, -1.0);  // x100 in energy, within the fall allowance
  EXPECT_NO_THROW(check_health(m, s));
  for (auto& v : s.particles.velocity_m_s) v = Vec3(0, 0, -0.1);
  EXPECT_NO_THROW(check_health(m, s));
  for (auto& v : s.particles.velocity_m_s) v = Vec3(5.0, 0, 0);  // x2500, far beyond any fall
  EXPECT_THROW(check_health(m, s), SimulationError);
  // without gravity, particles set moving from rest by a tool are no blow-up
  m.gravity_m_s2.setZero();
  for (auto& v : s.particles.velocity_m_s) v.setZero();
  EXPECT_NO_THROW(check_health(m, s));
  for (auto& v : s.particles.velocity_m_s) v = Vec3(0.5, 0, 0);
  EXPECT_NO_THROW(check_health(m, s));
}

TEST(Health, NaNAndRunawayAndEscapeAreReported) {
  Model m;
  m.shapes = test::six_prototypes();
  m.domain_min_m = Vec3::Constant(-1);
  m.domain_max_m = Vec3::Constant(1);
  State s;
  add_particle(m, s, 0, 0.014, Pose{}, Vec3::Zero());
  EXPECT_NO_THROW(check_health(m, s));
  s.particles.velocity_m_s[0] = Vec3(100, 0, 0);
  EXPECT_THROW(check_health(m, s), SimulationError);
  s.particles.velocity_m_s[0] = Vec3(0, std::nan(""), 0);
  EXPECT_THROW(check_health(m, s), SimulationError);
  s.particles.velocity_m_s[0].setZero();
  s.particles.position_m[0] = Vec3(0, 0, 2);
  try {
    check_health(m, s);
    FAIL();
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos);
  }
}

}  // namespace
}  // namespace dem
