#include "dem/integrator.h"
#include "dem/parallel.h"
#include "dem/small_angle.h"

#include <cmath>

namespace dem {
namespace {

// exact flow of the free body restricted to rotation about body axis k for time h:
// the body turns by angle pi_k / I_k * h about its k axis, so in the body frame the
// angular momentum turns the other way. Written out (one sincos of the half angle,
// the two components that change) rather than through Eigen's AngleAxis, which
// builds a rotation matrix and a quaternion with two sincos per call; the axis a
// template argument, so that the quaternion product with (ch, sh e_k) touches only
// the components it changes (the same sums as the full product, less its terms in 0).
template <int k>
void rotate_about_axis(double h, const Vec3& inertia, Vec3& body_momentum, Quat& q) {
  const double angle = body_momentum[k] / inertia[k] * h;
  double sh = 0.0, ch = 1.0;  // of the half angle
  small_angle_sincos(0.5 * angle, sh, ch);
  const double c = ch * ch - sh * sh, s = 2.0 * sh * ch;  // of the angle
  constexpr int i = (k + 1) % 3, j = (k + 2) % 3;  // the plane turned, right-handed about k
  const double pi = body_momentum[i], pj = body_momentum[j];
  body_momentum[i] = c * pi + s * pj;
  body_momentum[j] = c * pj - s * pi;
  // q * (ch, sh e_k): w ch - sh v_k, and ch v + sh w e_k + sh v x e_k, where
  // v x e_k = v_j e_i - v_i e_j
  const double w = q.w(), vk = q.vec()[k], vi = q.vec()[i], vj = q.vec()[j];
  q.w() = w * ch - vk * sh;
  q.vec()[k] = ch * vk + w * sh;
  q.vec()[i] = ch * vi + vj * sh;
  q.vec()[j] = ch * vj - vi * sh;
}

// The free rotation of `lanes` bodies at once, sub-rotation by sub-rotation: each
// body's five sub-rotations are a chain of dependent divisions and polynomials
// (latency-bound, one body at a time), and the bodies' chains are independent, so
// that turned together they overlap in the core. Each body's operations are
// those of rotate_free_body, in its order: the same bits.
template <int lanes>
void rotate_free_bodies(Quat* const (&q)[lanes], const Vec3* const (&angular_momentum_world)[lanes],
                        const Vec3* const (&inertia)[lanes], double dt) {
  Vec3 pi[lanes];
  for (int l = 0; l < lanes; ++l) pi[l] = q[l]->conjugate() * *angular_momentum_world[l];
  // symmetric Strang splitting 1-2-3-2-1: second order, symplectic, time-reversible
  for (int l = 0; l < lanes; ++l) rotate_about_axis<0>(0.5 * dt, *inertia[l], pi[l], *q[l]);
  for (int l = 0; l < lanes; ++l) rotate_about_axis<1>(0.5 * dt, *inertia[l], pi[l], *q[l]);
  for (int l = 0; l < lanes; ++l) rotate_about_axis<2>(dt, *inertia[l], pi[l], *q[l]);
  for (int l = 0; l < lanes; ++l) rotate_about_axis<1>(0.5 * dt, *inertia[l], pi[l], *q[l]);
  for (int l = 0; l < lanes; ++l) rotate_about_axis<0>(0.5 * dt, *inertia[l], pi[l], *q[l]);
  for (int l = 0; l < lanes; ++l) q[l]->normalize();
}

double damped(double force, double velocity, double alpha) {
  // Cundall's local damping: a fraction of the force opposing the motion
  return force - alpha * std::abs(force) * (velocity > 0.0 ? 1.0 : velocity < 0.0 ? -1.0 : 0.0);
}

}  // namespace

void rotate_free_body(Quat& q, const Vec3& angular_momentum_world, const Vec3& inertia, double dt) {
  rotate_free_bodies<1>({&q}, {&angular_momentum_world}, {&inertia}, dt);
}

void integrate_particles(const Model& model, State& state) {
  Particles& p = state.particles;
  const Workspace& w = state.work;
  const double dt = model.dt_s;
  const double alpha = model.global_damping;
  const int n = static_cast<int>(p.size());
  const auto kick = [&](size_t k) {
    Vec3 force = p.force_N[k] + p.mass_kg[k] * model.gravity_m_s2;
    Vec3 torque = p.torque_N_m[k];
    if (alpha > 0.0) {
      const Vec3& omega = w.angular_velocity_rad_s[k];
      for (int c = 0; c < 3; ++c) {
        force[c] = damped(force[c], p.velocity_m_s[k][c], alpha);
        torque[c] = damped(torque[c], omega[c], alpha);
      }
    }
    p.velocity_m_s[k] += (dt / p.mass_kg[k]) * force;
    p.position_m[k] += dt * p.velocity_m_s[k];
    p.angular_momentum_kg_m2_s[k] += dt * torque;
  };
  // the particles kLanes at a time (rotate_free_bodies), the last ones alone
  constexpr int kLanes = 8;
  const int groups = n / kLanes;
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
  for (int c = 0; c < groups; ++c) {
    const size_t k = kLanes * static_cast<size_t>(c);
    Quat* q[kLanes];
    const Vec3* l[kLanes];
    const Vec3* inertia[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      kick(k + j);
      q[j] = &p.orientation[k + j];
      l[j] = &p.angular_momentum_kg_m2_s[k + j];
      inertia[j] = &p.inertia_kg_m2[k + j];
    }
    rotate_free_bodies<kLanes>(q, l, inertia, dt);
  }
  for (size_t k = kLanes * static_cast<size_t>(groups); k < static_cast<size_t>(n); ++k) {
    kick(k);
    rotate_free_body(p.orientation[k], p.angular_momentum_kg_m2_s[k], p.inertia_kg_m2[k], dt);
  }
}

void advance_bodies(const Model& model, State& state) {
  const double dt = model.dt_s;
  for (BodyState& b : state.bodies) {
    b.pose.position_m += dt * b.velocity_m_s;
    const double rate = b.angular_velocity_rad_s.norm();
    if (rate > 0.0)
      b.pose.orientation = (Quat(Eigen::AngleAxisd(rate * dt, b.angular_velocity_rad_s / rate)) * b.pose.orientation).normalized();
  }
}

}  // namespace dem
