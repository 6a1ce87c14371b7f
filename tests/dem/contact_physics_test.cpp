// Analytic checks of the contact law through the whole step: impacts, friction
// on an incline, rest on a plate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/particles.h"
#include "dem/step.h"
#include "spring_dashpot_oracle.h"
#include "test_shapes.h"

namespace dem {
namespace {

constexpr double kSize = 0.014;  // m

// a cube resting face-down just above the floor (z = 0), gravity off unless asked
State cube_above_floor(const Model& m, double gap_m, const Vec3& velocity_m_s) {
  State s;
  init_bodies(m, s);
  add_particle(m, s, 0, kSize, Pose{Vec3(0, 0, 0.5 * kSize + gap_m), Quat::Identity()}, velocity_m_s);
  return s;
}

// normal impact on the floor; returns the rebound speed ratio
double rebound_ratio(double damping_ratio, double dt_s) {
  Model m = test::model_with_floor();
  m.gravity_m_s2.setZero();
  m.dt_s = dt_s;
  ContactParameters p;
  p.damping_ratio = damping_ratio;
  m.set_parameters(0, 1, p);
  State s = cube_above_floor(m, 1e-4, Vec3(0, 0, -0.5));
  while (s.particles.velocity_m_s[0].z() < 0.0 || s.particles.position_m[0].z() < 0.5 * kSize + 1e-4) step(m, s);
  return s.particles.velocity_m_s[0].z() / 0.5;
}

TEST(ContactPhysics, UndampedImpactConservesKineticEnergy) {
  // the linear spring is integrated by leapfrog: the energy error over one contact
  // scales as (omega dt)^2. At dt = 1e-5 s, omega dt = dt sqrt(KN / m) = 0.044 for a
  // 14 mm cube, so the rebound speed must match within 0.5 %.
  EXPECT_NEAR(rebound_ratio(0.0, 1e-5), 1.0, 5e-3);
}

// the oracle for a 14 mm cube pressed flat: k = KN
double oracle_restitution(double beta) {
  return test::spring_dashpot_restitution(2400.0 * kSize * kSize * kSize, 1.30e5, beta);
}

TEST(ContactPhysics, DampedImpactReboundsWithTheRestitutionOfBetaD) {
  for (double beta : {0.02, 0.1, 0.3}) {
    // the no-tension clip ends the contact before the overlap closes, so e sits above
    // the textbook exp(-pi beta / sqrt(1 - beta^2)); the oracle integrates the same law
    const double textbook = std::exp(-std::numbers::pi * beta / std::sqrt(1.0 - beta * beta));
    const double e = oracle_restitution(beta);
    EXPECT_GE(e, textbook - 1e-9);
    // the engine's leapfrog at dt = 1e-5 s (omega dt = 0.044): within 0.5 %
    EXPECT_NEAR(rebound_ratio(beta, 1e-5), e, 5e-3) << "beta " << beta;
  }
  // for the paper's beta_d = 0.02 the clip hardly matters: e = 0.94
  EXPECT_NEAR(oracle_restitution(0.02), 0.94, 0.005);
  // different damping ratios must give measurably different rebounds
  EXPECT_GT(rebound_ratio(0.0, 1e-5) - rebound_ratio(0.1, 1e-5), 0.2);
}

TEST(ContactPhysics, ImpactAtThePaperTimeStepStaysStable) {
  // at the default dt = 1.216e-4 s, omega dt = 0.54 for a 14 mm cube: still stable,
  // the rebound within 10 % of elastic (the discretisation error of so few steps)
  EXPECT_NEAR(rebound_ratio(0.0, 1.216e-4), 1.0, 0.10);
}

// cube on a plate tilted by theta: gravity tilted instead of the plate
// returns the velocity at the end; accel_m_s2 is the mean acceleration along the
// slope and displacement_m the distance travelled while measuring
Vec3 slide_velocity_after(double theta_deg, double time_s, double& accel_m_s2, double& displacement_m) {
  Model m = test::model_with_floor();
  m.dt_s = 1e-5;  // resolve the contact well (omega dt = 0.044): this checks friction, not the integrator
  const double theta = theta_deg * std::numbers::pi / 180.0;
  m.gravity_m_s2 = 9.81 * Vec3(std::sin(theta), 0, -std::cos(theta));
  State s = cube_above_floor(m, -m.gravity_m_s2.norm() * 0.0066 / 1.3e5, Vec3::Zero());
  // settle the normal contact first with sideways motion blocked by friction
  const int settle = static_cast<int>(0.05 / m.dt_s);
  for (int i = 0; i < settle; ++i) step(m, s);
  const Vec3 v0 = s.particles.velocity_m_s[0];
  const int n = static_cast<int>(time_s / m.dt_s);
  const Vec3 x0 = s.particles.position_m[0];
  for (int i = 0; i < n; ++i) step(m, s);
  displacement_m = (s.particles.position_m[0] - x0).norm();
  accel_m_s2 = (s.particles.velocity_m_s[0].x() - v0.x()) / (n * m.dt_s);
  return s.particles.velocity_m_s[0];
}

TEST(ContactPhysics, CubeOnInclineBelowFrictionAngleStays) {
  double a = 0.0, moved = 0.0;
  slide_velocity_after(30.0, 0.3, a, moved);
  // stuck: only the elastic shear (m g sin(theta) / KS = 3e-7 m) and a decaying
  // rocking remain; sliding at the 40 deg rate would cover a t^2 / 2 = 0.047 m
  EXPECT_LT(moved, 5e-6);
}

TEST(ContactPhysics, CubeOnInclineAboveFrictionAngleSlidesWithCoulombAcceleration) {
  const double theta = 40.0 * std::numbers::pi / 180.0;
  const double expected = 9.81 * (std::sin(theta) - std::tan(35.0 * std::numbers::pi / 180.0) * std::cos(theta));
  double a = 0.0, moved = 0.0;
  slide_velocity_after(40.0, 0.3, a, moved);
  EXPECT_NEAR(a, expected, 0.02 * expected);
}

TEST(ContactPhysics, CubeRestingFaceDownComesToRestAndStays) {
  // released 1 mrad off flat at its static overlap: the rocking dies out, then
  // nothing creeps or rocks. (Dropped from a height instead, a flat cube's bounces
  // amplify any tilt, physically: the leading edge lands first. That is not this test.)
  Model m = test::model_with_floor();
  State s;
  init_bodies(m, s);
  const double mass = 2400.0 * kSize * kSize * kSize, static_overlap = mass * 9.81 / 1.30e5;
  const Quat tilt(Eigen::AngleAxisd(1e-3, Vec3(1, 1, 0).normalized()));
  add_particle(m, s, 0, kSize, Pose{Vec3(0, 0, 0.5 * kSize - static_overlap + 0.5 * kSize * 1e-3), tilt});
  for (int i = 0; i < static_cast<int>(0.5 / m.dt_s); ++i) step(m, s);
  const Vec3 x0 = s.particles.position_m[0];
  const Quat q0 = s.particles.orientation[0];
  double worst_speed = 0.0, worst_spin = 0.0;
  for (int i = 0; i < static_cast<int>(0.5 / m.dt_s); ++i) {
    step(m, s);
    worst_speed = std::max(worst_speed, s.particles.velocity_m_s[0].norm());
    worst_spin = std::max(worst_spin, s.work.angular_velocity_rad_s[0].norm());
  }
  EXPECT_LT((s.particles.position_m[0] - x0).norm(), 1e-7);  // no creep
  EXPECT_LT(s.particles.orientation[0].angularDistance(q0), 1e-6);  // no rocking
  EXPECT_LT(worst_speed, 1e-5);
  EXPECT_LT(worst_spin, 1e-3);
  // flat again, and the floor carries the weight
  EXPECT_GT(s.particles.orientation[0].toRotationMatrix()(2, 2), 1.0 - 1e-9);
  EXPECT_NEAR(s.bodies[0].force_N.z(), -mass * 9.81, 1e-3 * mass * 9.81);
}

TEST(ContactPhysics, TiltedCubeFallsFlat) {
  // a cube landing on an edge must rotate onto a face: the contact point has to
  // follow the deeper side
  Model m = test::model_with_floor();
  State s;
  init_bodies(m, s);
  const Quat tilt(Eigen::AngleAxisd(0.2, Vec3::UnitY()));
  add_particle(m, s, 0, kSize, Pose{Vec3(0, 0, 0.5 * kSize * (std::cos(0.2) + std::sin(0.2)) + 1e-4), tilt});
  for (int i = 0; i < static_cast<int>(1.0 / m.dt_s); ++i) step(m, s);
  const Vec3 up = s.particles.orientation[0] * Vec3::UnitZ();
  // one of the cube's axes must point straight up again
  const Mat3 r = s.particles.orientation[0].toRotationMatrix();
  const double best = r.row(2).cwiseAbs().maxCoeff();
  EXPECT_GT(best, 1.0 - 1e-6) << up.transpose();
  EXPECT_NEAR(s.particles.position_m[0].z(), 0.5 * kSize, 1e-4);
}

}  // namespace
}  // namespace dem

namespace dem {
namespace {

// kinetic (translation + rotation) plus gravitational energy of particle 0 (J)
double mechanical_energy_J(const State& s, double g) {
  const Particles& p = s.particles;
  const Vec3 pi = p.orientation[0].conjugate() * p.angular_momentum_kg_m2_s[0];
  return 0.5 * p.mass_kg[0] * p.velocity_m_s[0].squaredNorm() +
         0.5 * (pi.array().square() / p.inertia_kg_m2[0].array()).sum() + p.mass_kg[0] * g * p.position_m[0].z();
}

TEST(ContactPhysics, DroppedParticlesOfEveryShapeNeverGainEnergy) {
  // the smallest particles of the default GSD at the paper's dt, in random
  // orientations, bouncing and tumbling on a plate for 0.8 s: a contact law that
  // pumps energy throws them higher than they fell from (seen with the depth law:
  // 12 m/s). Allowed: the elastic energy stored in a contact (< 1 % of the drop
  // energy at these overlaps) and the leapfrog's bounded energy error.
  Model m = test::model_with_floor();
  const double drop_m = 0.02, size = 0.010, g = 9.81;
  for (int shape = 0; shape < 6; ++shape)
    for (int trial = 0; trial < 8; ++trial) {
      State s;
      init_bodies(m, s);
      const Vec3 axis = Vec3(std::sin(1.7 * trial + shape), std::cos(2.3 * trial), 0.4 + 0.1 * shape).normalized();
      add_particle(m, s, shape, size, Pose{Vec3(0, 0, drop_m + 1.3 * size), Quat(Eigen::AngleAxisd(0.9 * trial + 0.3 * shape + 0.1, axis))});
      const double e0 = mechanical_energy_J(s, g), drop_energy = s.particles.mass_kg[0] * g * drop_m;
      double worst_gain = 0.0;
      for (int i = 0; i < static_cast<int>(0.8 / m.dt_s); ++i) {
        step(m, s);
        worst_gain = std::max(worst_gain, mechanical_energy_J(s, g) - e0);
      }
      EXPECT_LT(worst_gain, 0.01 * drop_energy) << "shape " << shape << " trial " << trial;
      EXPECT_LT(mechanical_energy_J(s, g), e0 - 0.05 * drop_energy) << "no dissipation? shape " << shape;
      EXPECT_GT(s.particles.position_m[0].z(), 0.0);
    }
}

}  // namespace
}  // namespace dem

// Rolling resistance (mu_r > 0): the rolling torque grows at the rocking stiffness
// k A / (4 pi) times the rolled angle, against the rolling, and stops at mu_r F_n R.
TEST(RollingResistance, GrowsElasticallyThenHoldsAtMuRTimesFnTimesR) {
  dem::ContactParameters p;
  p.damping_ratio = 0.0;  // no rocking dashpot: the spring alone
  p.rolling_resistance = 0.1;
  dem::NormalSpring spring;
  spring.force_N = 10.0;
  spring.stiffness_N_m = 1e5;
  spring.patch_area_m2 = 1e-4;
  const dem::Vec3 normal(0, 0, 1), rolling(1.0, 0, 0);  // rad/s about an in-plane axis
  const double dt = 1e-4, radius = 0.005, mu = p.friction_coefficient();
  const double k_rock = spring.stiffness_N_m * spring.patch_area_m2 / (4.0 * std::numbers::pi);
  const double limit = 0.1 * 10.0 * radius;
  dem::ContactHistory h;
  dem::Vec3 torque = dem::Vec3::Zero();
  for (int n = 1; n <= 10; ++n) torque = dem::patch_couple(p, mu, spring, 10.0, normal, rolling, 1e-6, radius, dt, h);
  EXPECT_NEAR(torque.x(), -10 * k_rock * dt, 1e-15);  // elastic, against the rolling
  EXPECT_EQ(torque.y(), 0.0);
  for (int n = 11; n <= 200; ++n) torque = dem::patch_couple(p, mu, spring, 10.0, normal, rolling, 1e-6, radius, dt, h);
  EXPECT_NEAR(torque.x(), -limit, 1e-15);  // capped
  // rolling back unloads elastically from the cap
  torque = dem::patch_couple(p, mu, spring, 10.0, normal, -rolling, 1e-6, radius, dt, h);
  EXPECT_NEAR(torque.x(), -limit + k_rock * dt, 1e-15);

  p.rolling_resistance = 0.0;  // the paper's model: no such torque
  dem::ContactHistory none;
  EXPECT_EQ(dem::patch_couple(p, mu, spring, 10.0, normal, rolling, 1e-6, radius, dt, none).norm(), 0.0);
}

// The normal force of the Coulomb limit: a sliding contact that opens (v_n > 0) has its
// normal force lowered by the dashpot; with coulomb_on_elastic_force the limit ignores that.
// A grain on a plate (0.01 kg, the plate kinematic), 10 N of spring, opening at 0.05 m/s.
TEST(CoulombLimit, OnTheElasticForceIgnoresTheNormalDashpot) {
  dem::ContactParameters p;
  p.damping_ratio = 0.3;
  dem::NormalSpring spring;
  spring.force_N = 10.0;
  spring.stiffness_N_m = 1e5;
  spring.patch_area_m2 = 1e-4;
  const dem::ContactBody plate, grain{100.0, dem::Vec3::Zero(), dem::Quat::Identity(), dem::Vec3::Zero()};
  const dem::Vec3 normal(0, 0, 1), velocity(1.0, 0, 0.05);  // sliding fast along x, opening
  const double mu = p.friction_coefficient(), dt = 1e-4;
  const double dashpot_N = 2.0 * 0.3 * std::sqrt(0.01 * 1e5) * 0.05;

  dem::ContactHistory total_history;
  const dem::ContactForce total = dem::contact_force(p, mu, spring, normal, velocity, plate, grain, dt, total_history);
  EXPECT_NEAR(total.normal_force_N, 10.0 - dashpot_N, 1e-12);
  EXPECT_NEAR(-total.force_on_b_N.x(), mu * (10.0 - dashpot_N), 1e-12);  // the lowered limit

  p.coulomb_on_elastic_force = true;
  dem::ContactHistory elastic_history;
  const dem::ContactForce elastic = dem::contact_force(p, mu, spring, normal, velocity, plate, grain, dt, elastic_history);
  EXPECT_NEAR(elastic.normal_force_N, 10.0 - dashpot_N, 1e-12);  // the normal force itself is the same
  EXPECT_NEAR(-elastic.force_on_b_N.x(), mu * 10.0, 1e-12);
}
