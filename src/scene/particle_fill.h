// Filling a box with particles before the pile protocol drops them: sizes from the
// GSD, prototypes in proportion to their weights, random orientations, all drawn
// from (seed, particle index). Particles are packed in shelves of their oriented
// bounding boxes, so no two overlap at the start. Measured for the six prototypes
// and 10-20 mm: 8 % solid, four times a lattice at the largest bounding sphere
// (2 %), so the column is about 7 times as tall as the settled heap (55-60 %).
#pragma once

#include <cstdint>

#include "dem/grain_size_distribution.h"
#include "dem/model.h"
#include "dem/state.h"

namespace scene {

struct FillRegion {
  dem::Vec3 min_m = dem::Vec3::Zero();  // the particles' bounding boxes stay inside
  dem::Vec3 max_m = dem::Vec3::Zero();
  double gap_m = 0.0005;                // clearance between neighbouring boxes
};

struct FillResult {
  size_t placed = 0;
  double solid_volume_m3 = 0.0;
  double top_m = 0.0;    // highest point of any placed particle
  bool region_full = false;  // stopped because the region had no room left
};

// Adds particles to state until their solid volume reaches target_solid_volume_m3
// or the region is full.
FillResult fill_region(const dem::Model& model, dem::State& state, const FillRegion& region,
                       const dem::GrainSizeDistribution& gsd, double target_solid_volume_m3, std::uint64_t seed);

}  // namespace scene
