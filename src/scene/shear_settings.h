// The `shear:` section of a shear-test scene (docs/shear-test.md): a DEM direct-shear box of
// the scene's grains, for the friction angles of the simulated material. Two kinds:
//   box:   a split box; the lower half (a tray: floor and two end walls up to the shear
//          plane) moves along +x under the upper half (two frictionless end walls), so the
//          grains shear across the plane: phi between grains;
//   plate: a box of grains (frictionless walls) on a plate of the bucket material that
//          slides along +x beneath them: delta between the grains and the bucket.
// The normal force on the sheared plane is the weight of the grains above it (the
// frictionless walls carry none of it).
#pragma once

#include "scene/config.h"

namespace scene {

enum class ShearKind { box, plate };

struct ShearSettings {
  ShearKind kind = ShearKind::box;
  double length_m = 0.20;           // inner length of the box along x (the shear direction)
  double width_m = 0.10;            // between the frictionless side plates
  double height_m = 0.14;           // the grains are struck off at this height above the floor
  double plane_height_m = 0.05;     // box: height of the shear plane above the tray floor
  double gap_m = 0.002;             // between the lower half and the upper walls
  double wall_height_m = 0.45;      // of the upper walls above the floor: room for the drops
  double speed_m_s = 0.02;          // of the lower half
  double displacement_m = 0.03;     // the lower half's travel
  double sample_interval_s = 0.01;  // of shear.csv
};

// Reads the section shear (cfg: the scene's root). Throws InputError naming the key.
ShearSettings read_shear_settings(const Config& cfg);

}  // namespace scene
