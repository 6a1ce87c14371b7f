// The contact stages of a step: world geometry, detection, forces, accumulation.
#pragma once

#include "dem/model.h"
#include "dem/state.h"

namespace dem {

// world vertices of particles and active parts, particle angular velocities
void update_world_geometry(const Model& model, State& state);

// common planes of the listed pairs (per-pair results in state.work). A particle
// pair that its last test found apart, and that has not moved enough since to
// close that gap, is not tested again and keeps its last (non-touching) result:
// exact, see separation_bound.h.
void detect_contacts(const Model& model, State& state);

// the contact law on touching pairs; updates the contact history
void compute_contact_forces(const Model& model, State& state);

// per-particle and per-part sums, in a fixed order whatever the thread count
void accumulate_forces(const Model& model, State& state);

// After detection: the touching pairs (particle and particle-part), and how many of
// them had their face search skipped at that detection, a steady face standing in
// (steady_face.h): a measure of how much of the face search the exact skip saves.
struct SteadyFaceCount {
  long touching = 0;
  long steady = 0;
};
SteadyFaceCount count_steady_faces(const State& state);

}  // namespace dem
