// Adding and removing particles of a State.
#pragma once

#include <functional>

#include "dem/model.h"
#include "dem/state.h"

namespace dem {

// Adds a particle of prototype `shape` and size d (m): mass rho d^3, inertia rho d^5 I_unit.
// Returns its index. Invalidates the neighbour lists.
int add_particle(const Model& model, State& state, int shape, double size_m, const Pose& pose,
                 const Vec3& velocity_m_s = Vec3::Zero());

// Removes every particle for which remove(i) is true; keeps the order of the rest
// and the contact history of the pairs that remain. Returns how many were removed.
size_t remove_particles(State& state, const std::function<bool(int)>& remove);

// Adds the model's bodies to the state at the given poses (identity by default).
void init_bodies(const Model& model, State& state);

}  // namespace dem
