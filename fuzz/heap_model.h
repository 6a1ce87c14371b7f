// The small model the checkpoint seeds are made for (make_seeds.cpp) and the checkpoint
// target steps a loaded State with: the prototype library's grains falling onto a slab.
#pragma once

#include <cstdint>
#include <filesystem>

#include "dem/model.h"
#include "dem/particles.h"
#include "dem/state.h"
#include "scene/prototype_library.h"

namespace fuzz {

inline constexpr std::uint64_t kHeapModelHash = 42;

inline dem::Model heap_model() {
  dem::Model model;
  model.shapes = scene::load_prototype_library(std::filesystem::path(BUCKETDEM_SOURCE_DIR) / "assets/prototypes.yaml");
  dem::KinematicBody floor;
  std::vector<dem::Vec3> box;
  for (int i = 0; i < 8; ++i) box.emplace_back(i & 1 ? 0.2 : -0.2, i & 2 ? 0.2 : -0.2, i & 4 ? 0.0 : -0.05);
  floor.parts.push_back({"floor", dem::ConvexPolyhedron::hull(box), 1});
  model.bodies.push_back(floor);
  return model;
}

}  // namespace fuzz
