// Time integration of the particles: leapfrog for translation, and for rotation
// a symplectic splitting of the free rigid body on the angular momentum
// (Dullweber, Leimkuhler & McLachlan 1997), exact rotations about the principal axes.
#pragma once

#include "dem/model.h"
#include "dem/state.h"

namespace dem {

// Advances particles by dt from their accumulated contact forces and torques
// (state.particles.force_N / torque_N_m) plus gravity and global damping.
void integrate_particles(const Model& model, State& state);

// Moves kinematic bodies by their velocities over dt (a driver may overwrite the
// pose and velocities before each step to follow a trajectory).
void advance_bodies(const Model& model, State& state);

// One free-rotation step of dt (s) for principal moments I (kg m^2): updates the
// orientation; the world angular momentum is unchanged. Exposed for tests.
void rotate_free_body(Quat& orientation, const Vec3& angular_momentum_world, const Vec3& inertia_kg_m2, double dt_s);

}  // namespace dem
