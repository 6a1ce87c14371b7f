// Two-level neighbour search (the paper's TLS): a uniform grid of cubic cells,
// then bounding spheres. Builds Verlet lists with a skin, rebuilt only when a
// particle or a body has moved far enough to make a missed contact possible.
#pragma once

#include "dem/model.h"
#include "dem/state.h"

namespace dem {

// Rebuilds the lists if they are invalid or stale; carries the history of pairs
// that stay listed. Returns true if it rebuilt.
bool update_neighbour_lists(const Model& model, State& state);

// bounding radius of particle i (m)
inline double particle_radius_m(const Model& model, const State& state, size_t i) {
  return state.particles.size_m[i] *
         model.shapes[static_cast<size_t>(state.particles.shape[i])].shape.bounding_radius_m();
}

}  // namespace dem
