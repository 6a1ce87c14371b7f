// The order of the particles in a State. A contact query reads both particles of a
// pair, and the force sum of a particle reads all its pairs: when neighbours in
// space are neighbours in memory, those reads hit the cache. The neighbour search
// keeps the particles in the order of a space-filling (Morton) curve of cells one
// largest particle diameter wide (as MD codes do): at a list build, in sets of
// kMinSortedParticles or more, once enough of them are out of order. On the 17 000
// bench bed that is 17 % more particle-steps per second than the pour's own order
// (docs/benchmarks.md).
//
// A particle's index is therefore not an identity: it may change at any list
// build. Its size, shape and everything else travel with it; a reordering carries
// the neighbour lists, the contact histories and the workspace's records, so the
// physics is unchanged but for round-off (a pair whose ends swap sides is computed
// from the other side; sums run in another order).
#pragma once

#include <vector>

#include "dem/model.h"
#include "dem/state.h"

namespace dem {

// the neighbour search sorts sets of at least this many particles
inline constexpr size_t kMinSortedParticles = 1000;
// and only once more than one particle in this many is out of curve order
inline constexpr size_t kSortBreaksPerParticle = 100;

// The curve order of the particles at their current positions, ties by index:
// order[k] is the index of the particle that should come k-th.
std::vector<int> curve_order(const Model& model, const State& state);

// Makes particle order[k] the k-th one (order: a permutation of the indices),
// carrying the neighbour lists (pairs renamed; a pair whose ends swap becomes the
// mirrored pair: normal, shear, rolling couple negated), the contact histories,
// and the workspace's per-particle and per-pair values. The records of the exact
// skips (separation_bound.h, steady_face.h) go with the pairs that keep their
// sides; a mirrored pair is tested afresh at the next step.
void reorder_particles(State& state, const std::vector<int>& order);

// Sorts the particles along the curve if more than 1 in kSortBreaksPerParticle
// are out of order (a particle with a larger key than the next one's); returns
// false, changing nothing, if not.
bool sort_particles_along_curve(const Model& model, State& state);

}  // namespace dem
