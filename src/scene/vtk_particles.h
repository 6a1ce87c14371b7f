// Particle snapshots as VTK XML PolyData (.vtp) that ParaView opens: each particle is
// its prototype polyhedron scaled by its size, rotated and moved, written as polygons,
// with per-polygon data id, shape_id, size_m, speed_m_s and the vectors velocity_m_s,
// angular_velocity_rad_s and contact_force_N (one value per face, the same for all faces
// of a particle, so that colouring by any of them works at once).
// Input is plain arrays, not the engine's State. Written atomically.
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "dem/convex_polyhedron.h"
#include "dem/types.h"

namespace scene {

struct ParticleSnapshot {
  double time_s = 0.0;
  std::span<const dem::Vec3> positions_m;
  std::span<const dem::Quat> orientations;       // body -> world
  std::span<const double> sizes_m;               // prototype scale (a unit-volume prototype has volume size^3)
  std::span<const int> shape_ids;                // index into prototypes
  std::span<const dem::Vec3> velocities_m_s;     // empty: speeds written as 0
  std::span<const dem::ConvexPolyhedron> prototypes;
  std::span<const dem::Vec3> angular_velocities_rad_s;  // world frame; empty: written as 0
  std::span<const dem::Vec3> contact_forces_N;          // sum over each particle's contacts; empty: 0
};

// Throws std::invalid_argument for arrays of different lengths or a bad shape id,
// OutputError when the file cannot be written.
void write_particles_vtp(const std::filesystem::path& file, const ParticleSnapshot& snapshot);

// What read_particles_vtp gives back: the poses, sizes, shapes and speeds of the writer's
// input, owned (the vectors are for ParaView).
struct ParticleSnapshotData {
  double time_s = 0.0;
  std::vector<dem::Vec3> positions_m;
  std::vector<dem::Quat> orientations;  // body -> world
  std::vector<double> sizes_m;
  std::vector<int> shape_ids;
  std::vector<double> speeds_m_s;
};

// Reads a file written by write_particles_vtp (that format only: ascii, the same
// arrays) back into poses. The file holds world vertices, so each particle's position
// and orientation are recovered by fitting its prototype's vertices (scaled by size_m)
// to them (a rigid least-squares fit); prototypes must be the library the run used.
// Throws InputError naming the file for anything else: a missing array, counts that do
// not add up, a shape id without a prototype, faces or vertices that do not match the
// prototype (a different library).
ParticleSnapshotData read_particles_vtp(const std::filesystem::path& file,
                                        std::span<const dem::ConvexPolyhedron> prototypes);

}  // namespace scene
