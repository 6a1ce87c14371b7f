// An impact far from the line through the centroid: a bar dropped flat onto a narrow
// support under one end. The struck end moves mostly by rotating, so the contact's
// mode has the effective mass m_n = 1 / (1/m + r^2 / I) (m / 3.5 here), and its
// dashpot must be tuned to m_n for beta_d to be the damping ratio of that mode
// (docs/contact-law.md). Tuned to m instead, the end rebounds as if damped at
// beta_d sqrt(m / m_n): 0.56 for 0.3, and the explicit step of that over-damped
// mode is what made a grain wedged on the bin floor chatter for seconds (pile seed 11).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/particles.h"
#include "dem/step.h"
#include "spring_dashpot_oracle.h"
#include "test_shapes.h"

namespace dem {
namespace {

constexpr double kSize = 0.014;             // m: the bar's size d (volume d^3)
constexpr double kSupportWidth_m = 0.001;   // the part of the bar's end over the support
constexpr double kApproach_m_s = 0.5;

struct Bar {
  Model model;
  State state;
  double half_length_m, half_width_m;  // along x, and along y and z
};

// a 3:1:1 bar lying along x just above a support whose top face (z = 0) reaches
// kSupportWidth_m under the bar's +x end; gravity off
Bar bar_over_support(double damping_ratio) {
  Bar b;
  b.model.shapes.push_back(make_particle_shape("bar", test::box(Vec3(1.5, 0.5, 0.5)).vertices()));
  const ConvexPolyhedron& unit = b.model.shapes[0].shape;
  b.half_length_m = kSize * unit.vertices()[0].cwiseAbs().maxCoeff();
  b.half_width_m = kSize * unit.vertices()[0].cwiseAbs().minCoeff();
  KinematicBody support;
  support.name = "support";
  const double x0 = b.half_length_m - kSupportWidth_m;  // the support's inner edge
  support.parts.push_back(
      {"support", test::box(Vec3(0.01, 0.02, 0.005)).transformed(Mat3::Identity(), Vec3(x0 + 0.01, 0, -0.005), 1.0), 1});
  b.model.bodies.push_back(support);
  b.model.gravity_m_s2.setZero();
  b.model.dt_s = 1e-6;  // omega dt < 0.01 for the contact's mode: this checks the law, not the integrator
  ContactParameters p;
  p.damping_ratio = damping_ratio;
  b.model.set_parameters(0, 1, p);
  init_bodies(b.model, b.state);
  add_particle(b.model, b.state, 0, kSize, Pose{Vec3(0, 0, b.half_width_m + 1e-6), Quat::Identity()},
               Vec3(0, 0, -kApproach_m_s));
  return b;
}

bool touching(const State& s) {
  for (const ContactGeometry& g : s.work.part_contact)
    if (g.touching) return true;
  return false;
}

// the vertical speed of the bar's material point at the middle of the contact patch,
// after the impact, over the approach speed
double end_rebound_ratio(double damping_ratio) {
  Bar b = bar_over_support(damping_ratio);
  bool touched = false;
  for (int n = 0; n < 200000 && !(touched && !touching(b.state)); ++n) {
    step(b.model, b.state);
    touched = touched || touching(b.state);
  }
  EXPECT_TRUE(touched);
  const Particles& p = b.state.particles;
  const Vec3 omega = p.orientation[0] * (p.orientation[0].conjugate() * p.angular_momentum_kg_m2_s[0])
                                             .cwiseQuotient(p.inertia_kg_m2[0]);
  const Vec3 lever(b.half_length_m - 0.5 * kSupportWidth_m, 0, -b.half_width_m);
  const Vec3 patch = p.position_m[0] + p.orientation[0] * lever;
  return (p.velocity_m_s[0] + omega.cross(patch - p.position_m[0])).z() / kApproach_m_s;
}

// the oracle's mode: a box's moment about y, m (Lx^2 + Lz^2) / 12, and the patch's lever
struct Mode {
  double mass_kg, mode_mass_kg, stiffness_N_m;
};
Mode end_mode() {
  const Bar b = bar_over_support(0.0);
  const double m = b.state.particles.mass_kg[0];
  const double lx = 2.0 * b.half_length_m, lz = 2.0 * b.half_width_m;
  const double inertia = m * (lx * lx + lz * lz) / 12.0;
  const double r = b.half_length_m - 0.5 * kSupportWidth_m;
  // the Winkler stiffness of the patch: KN / d^2 times its area
  return {m, 1.0 / (1.0 / m + r * r / inertia), 1.30e5 / (kSize * kSize) * kSupportWidth_m * 2.0 * b.half_width_m};
}

double oracle_end_restitution(double damping_ratio) {
  const Mode mode = end_mode();
  return test::spring_dashpot_restitution(mode.mode_mass_kg, mode.stiffness_N_m, damping_ratio);
}

TEST(OffCentreImpact, TheStruckEndReboundsWithTheRestitutionOfBetaDOnItsEffectiveMass) {
  // What lies outside the 1-D model: the struck end slides as the bar turns (its bottom is
  // below the centroid), so friction takes some energy, and the patch tilts by ~0.05 rad
  // during the 2 ms contact, which moves the force's lever. Undamped, the 1-D model says
  // 1; measured 0.979. Those effects bound the tolerance below: 0.03.
  EXPECT_NEAR(end_rebound_ratio(0.0), 1.0, 0.03);
  for (double beta : {0.1, 0.3}) {
    const double e = oracle_end_restitution(beta);
    EXPECT_NEAR(end_rebound_ratio(beta), e, 0.03) << "beta " << beta;
  }
  // m_n = m / 3.5 here: a dashpot tuned to the whole mass damps this mode at
  // 0.3 sqrt(m / m_n) = 0.56, and the rebound would be 0.27 instead of 0.45: six times
  // the tolerance (with the dashpot on m the engine gives 0.60 for 0.1, against 0.74)
  const Mode mode = end_mode();
  EXPECT_NEAR(mode.mass_kg / mode.mode_mass_kg, 3.5, 0.05);
  EXPECT_GT(oracle_end_restitution(0.3) - oracle_end_restitution(0.3 * std::sqrt(mode.mass_kg / mode.mode_mass_kg)),
            0.15);
}

}  // namespace
}  // namespace dem
