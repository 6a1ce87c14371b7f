// Particle snapshots as VTK XML PolyData (.vtp) that ParaView opens: each particle is
// its prototype polyhedron scaled by its size, rotated and moved, written as polygons,
// with per-polygon data id, shape_id, size_m and speed_m_s (one value per face, the
// same for all faces of a particle, so that colouring by any of them works at once).
// Input is plain arrays, not the engine's State. Written atomically.
#pragma once

#include <filesystem>
#include <span>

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
};

// Throws std::invalid_argument for arrays of different lengths or a bad shape id,
// OutputError when the file cannot be written.
void write_particles_vtp(const std::filesystem::path& file, const ParticleSnapshot& snapshot);

}  // namespace scene
