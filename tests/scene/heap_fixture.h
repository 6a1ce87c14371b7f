// A few particles (60, the six prototypes of assets/prototypes.yaml) dropped into a corner
// of a floor slab: a small State with real contacts, shared by the scene tests.
#pragma once

#include <filesystem>
#include <vector>

#include "dem/particles.h"
#include "dem/random.h"
#include "dem/step.h"
#include "scene/prototype_library.h"

namespace scene::test_fixtures {

struct Heap {
  dem::Model model;
  dem::State state;
};

// the particles placed above the slab, not yet stepped
inline Heap falling_heap() {
  Heap s;
  s.model.shapes = load_prototype_library(std::filesystem::path(BUCKETDEM_SOURCE_DIR) / "assets/prototypes.yaml");
  dem::KinematicBody floor;
  floor.name = "floor";
  std::vector<dem::Vec3> box;
  for (int i = 0; i < 8; ++i) box.emplace_back(i & 1 ? 0.2 : -0.2, i & 2 ? 0.2 : -0.2, i & 4 ? 0.0 : -0.05);
  floor.parts.push_back({"slab", dem::ConvexPolyhedron::hull(box), 1});
  s.model.bodies.push_back(floor);
  dem::init_bodies(s.model, s.state);
  for (int i = 0; i < 60; ++i) {
    const dem::Vec3 x(0.03 * (i % 4), 0.03 * ((i / 4) % 4), 0.02 + 0.03 * (i / 16));
    const dem::Quat q(Eigen::AngleAxisd(6.0 * dem::random_uniform(5, 1, i), dem::Vec3(1, 2, 3).normalized()));
    dem::add_particle(s.model, s.state, i % 6, 0.012, dem::Pose{x, q});
  }
  return s;
}

}  // namespace scene::test_fixtures
