// The bodies of a shear test (scene/shear_settings.h) and the box the pile protocol fills:
//   upper (static): two frictionless end walls at x = -+length/2 (from the shear plane plus
//         the gap, or from the gap above the plate, to wall_height) and two frictionless
//         side plates at y = -+width/2 along the whole travel;
//   lower (moves along +x): box: a tray of the plate material, its floor's top at z = 0 and
//         two end walls up to the shear plane; plate: one slab of the bucket material, its
//         top at z = 0, long enough to stay under the grains over the whole travel.
// End walls are thicker than the travel, so the grains of one half that overhang the other
// half's moved wall rest on a wall's face, never over a hole.
#pragma once

#include <vector>

#include "dem/model.h"
#include "scene/bin_settings.h"
#include "scene/shear_settings.h"

namespace scene {

struct ShearBox {
  std::vector<dem::KinematicBody> bodies;  // world coordinates: every pose is the identity
  int upper_body = 0;
  int lower_body = 1;
  BinBodies fill_box;    // the box as the pile protocol sees it (bed mode: nothing removed)
  double plane_z_m = 0;  // the sheared plane: box mid-gap; plate the plate's top (z = 0)
  double area_m2 = 0;    // of the sheared plane at the start (length x width)
};

ShearBox build_shear_box(const ShearSettings& s);

}  // namespace scene
