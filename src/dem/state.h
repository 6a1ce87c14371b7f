// dem::State: everything that changes while stepping. Every stage of a step is
// stage(const Model&, State&). A checkpoint is a State (plus the Model's hash).
#pragma once

#include <cstdint>
#include <vector>

#include "dem/common_plane.h"
#include "dem/contact_law.h"
#include "dem/steady_face.h"
#include "dem/types.h"

namespace dem {

// per-particle arrays, index = particle id (structure of arrays: the hot loops
// touch only what they need)
struct Particles {
  // static per particle
  std::vector<int> shape;                   // index into Model::shapes
  std::vector<double> size_m;               // equal-volume cube side: volume = size^3
  std::vector<double> mass_kg;
  std::vector<Vec3> inertia_kg_m2;          // principal moments
  // dynamic
  std::vector<Vec3> position_m;             // centroid
  std::vector<Quat> orientation;            // body (principal) frame to world
  std::vector<Vec3> velocity_m_s;
  std::vector<Vec3> angular_momentum_kg_m2_s;  // world frame
  // results of the last step (for output)
  std::vector<Vec3> force_N;
  std::vector<Vec3> torque_N_m;

  size_t size() const { return position_m.size(); }

  // f(array) for every per-particle array above: for what moves all of them alike
  // (removing, reordering), so that no array can be forgotten
  template <class F>
  void for_each_array(F&& f) {
    f(shape), f(size_m), f(mass_kg), f(inertia_kg_m2), f(position_m), f(orientation), f(velocity_m_s);
    f(angular_momentum_kg_m2_s), f(force_N), f(torque_N_m);
  }
};

struct BodyState {
  Pose pose;                                     // body frame to world
  Vec3 velocity_m_s = Vec3::Zero();              // of the body origin
  Vec3 angular_velocity_rad_s = Vec3::Zero();    // world frame
  bool active = true;                            // inactive bodies (a removed gate) touch nothing
  // soil forces on the body from the last step (N, and N m about the body origin)
  Vec3 force_N = Vec3::Zero();
  Vec3 torque_N_m = Vec3::Zero();
  std::vector<Vec3> part_force_N;
  std::vector<Vec3> part_torque_N_m;
};

// a candidate pair of the neighbour list with what it remembers
struct ParticlePair {
  int a, b;  // a < b
  PlaneCache plane;
  ContactHistory history;
};

struct PartPair {
  int particle;
  int body, part;
  PlaneCache plane;  // normal from the particle (A) to the part (B)
  ContactHistory history;
};

// Verlet neighbour lists: pairs whose bounding spheres are within the skin
struct NeighbourLists {
  std::vector<ParticlePair> particle_pairs;  // sorted by (a, b)
  std::vector<PartPair> part_pairs;          // sorted by (body, part, particle)
  std::vector<Vec3> reference_position_m;    // particle positions at the last build
  std::vector<Pose> reference_body_pose;     // body poses at the last build
  std::vector<char> reference_body_active;   // body active flags at the last build
  bool valid = false;
  std::int64_t builds = 0;
};

// What a touching pair puts on its two bodies: the force on B (A gets the opposite) and
// each body's torque about its own centre (the force's moment plus the patch couple).
// Worked out by the forces stage, pair by pair, so that the sums per particle read one
// record per pair (they read the contact point from the geometry, 136 bytes a pair,
// and worked the moments out twice).
struct PairLoad {
  Vec3 force_on_b_N = Vec3::Zero();
  Vec3 torque_on_a_N_m = Vec3::Zero();  // about A's centre
  Vec3 torque_on_b_N_m = Vec3::Zero();  // about B's centre (for a part: its body's pose position)
};

// Values recomputed from the rest of the State at every step; never saved.
struct Workspace {
  std::vector<int> vertex_begin;           // particle i's world vertices start here
  std::vector<Vec3> world_vertices_m;
  std::vector<int> face_begin;                 // particle i's world face planes start here
  std::vector<Vec3> world_face_normals;        // unit outward normals
  std::vector<double> world_face_offsets_m;    // normal.dot(x) <= offset inside
  std::vector<Vec3> angular_velocity_rad_s;  // per particle, world frame
  std::vector<int> part_begin;                         // global index of body b's first part
  std::vector<std::vector<Vec3>> part_world_vertices_m;  // [part_begin[body] + part]
  std::vector<std::vector<Vec3>> part_world_face_normals;
  std::vector<std::vector<double>> part_world_face_offsets_m;
  // per-pair results of contact detection and forces
  std::vector<ContactGeometry> particle_contact;
  std::vector<PairLoad> particle_force;
  // particle_contact[k].touching, packed: the force sum of each particle reads it for
  // every neighbour, touching or not, and the geometry is 17 times larger
  std::vector<std::uint8_t> particle_touching;
  std::vector<ContactGeometry> part_contact;
  std::vector<PairLoad> part_force;  // A: the particle, B: the part
  std::vector<std::uint8_t> part_touching;  // part_contact[k].touching, packed
  // adjacency: for particle i, entries [adjacency_begin[i], adjacency_begin[i+1]) of
  // adjacency (pair index * 2 + side, side 0 = a, 1 = b) in increasing pair order
  std::vector<int> adjacency_begin, adjacency;
  std::vector<int> part_adjacency_begin, part_adjacency;
  // the exact skip of separated particle pairs (separation_bound.h)
  std::vector<std::int64_t> travel;            // per particle: odometer of its largest vertex displacement
  std::vector<std::int64_t> pair_clear_until;  // per particle pair: not tested while travel[a] + travel[b] < this
  std::vector<std::int64_t> part_pair_clear_until;  // per particle-part pair: travel[particle] + part_travel[part]
  std::int64_t clearance_builds = -1;          // the neighbour-list build those thresholds belong to
  // the exact skip of the face search of steady contacts (steady_face.h), per particle
  // pair and per particle-part pair; the parts' odometers, per part (part_begin order)
  std::vector<SteadyRecord> pair_steady, part_pair_steady;
  std::vector<std::int64_t> part_travel;
  std::int64_t steady_faces_used = 0;  // touching pairs whose steady face stood in, at the last detection
  // running sums of the pairs' expected costs: each thread's block of pairs (parallel.h)
  std::vector<std::int64_t> pair_cost_prefix, part_pair_cost_prefix;
  // time per stage (s), accumulated
  double neighbour_s = 0, detection_s = 0, force_s = 0, integration_s = 0;
};

struct State {
  double time_s = 0.0;
  std::int64_t step = 0;
  double checked_kinetic_energy_J = -1.0;  // at the last health check (< 0: none yet); not saved
  Particles particles;
  std::vector<BodyState> bodies;  // one per Model::bodies
  NeighbourLists neighbours;
  Workspace work;
};

}  // namespace dem
