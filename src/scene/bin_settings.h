// The soil bin of Nezami et al. (2007) (docs/scene-format.md, sections `bin` and
// `pile_box`): a floor, two side plates (frictional, or frictionless for a slice), two end walls and the pile box,
// built as kinematic bodies of thin convex slabs of material kPlateMaterial.
//
// World frame: x along the bin, y across it, z up; the floor's top face is z = 0 and
// the bin is centred on y = 0. The bucket digs towards +x (it opens towards +x,
// docs/bucket.md), so the pile box stands at the +x side of the bucket: its back plate
// at x = pile_box.start_x_m and its front plate, the gate the pile protocol removes,
// at x = start_x_m - pile_box.length_m, facing the bucket.
//
//   const scene::Config cfg = scene::Config::load("scenes/base.yaml", overrides);
//   scene::BinBodies bin = scene::read_bin(cfg);
//   model.bodies.insert(model.bodies.end(), bin.bodies.begin(), bin.bodies.end());
//   ...
//   state.bodies[offset + bin.gate_body].active = false;  // remove the gate
#pragma once

#include <vector>

#include "dem/model.h"
#include "scene/config.h"

namespace scene {

struct BinSettings {
  double width_m = 0.60;            // between the side plates' inner faces (paper)
  double length_m = 2.0;            // between the end walls' inner faces
  double wall_height_m = 0.70;      // side plates, end walls, pile box plates (paper)
  double plate_thickness_m = 0.02;  // every slab, floor included
  double box_length_m = 0.40;       // between the pile box plates' inner faces (paper)
  double box_start_x_m = 0.40;      // inner face of the box's back plate (+x side)
  // side plates of the frictionless mirror material: a slice of an infinitely wide bin (the
  // slope study's cheap piles, docs/validation.md) instead of the paper's frictional plates
  bool frictionless_sides = false;
};

struct BinBodies {
  BinSettings settings;
  // Parts in world coordinates: every body's pose is the identity.
  std::vector<dem::KinematicBody> bodies;
  int bin_body = 0;   // "bin": floor, side plates, end walls, the pile box's back plate (static)
  int gate_body = 1;  // "gate": the pile box's front plate; BodyState::active = false removes it

  // the space the particles may fill (inner faces, m)
  double bin_min_x_m = 0, bin_max_x_m = 0;      // end walls
  double inner_min_y_m = 0, inner_max_y_m = 0;  // side plates
  double floor_z_m = 0;                         // floor top
  double wall_top_z_m = 0;                      // top of every wall
  // the pile box (inner faces, m): gate at box_min_x_m, back plate at box_max_x_m; y as above
  double box_min_x_m = 0, box_max_x_m = 0;
};

// Reads the sections bin and pile_box of a scene (cfg: the scene's root) and builds
// the bodies. Throws InputError naming the key when a value is out of range or the
// pile box does not fit inside the bin.
BinBodies read_bin(const Config& cfg);

// The axis-aligned slab [lo, hi] as a convex polyhedron (hull of its 8 corners).
dem::ConvexPolyhedron box_slab(const dem::Vec3& lo_m, const dem::Vec3& hi_m);

}  // namespace scene
