#include "scene/shear_box.h"

#include <algorithm>
#include <string>

#include "scene/model_settings.h"

namespace scene {
namespace {

constexpr double kPlate_m = 0.02;  // side plates and floors: thick enough that no grain passes in a step

dem::KinematicPart slab(std::string name, const dem::Vec3& lo_m, const dem::Vec3& hi_m, int material) {
  return {std::move(name), box_slab(lo_m, hi_m), material};
}

}  // namespace

ShearBox build_shear_box(const ShearSettings& s) {
  ShearBox b;
  const double half_l = 0.5 * s.length_m, half_w = 0.5 * s.width_m;
  const double wall_m = s.displacement_m + 0.01;                         // thicker than the travel
  const double reach_m = half_l + wall_m + s.displacement_m + kPlate_m;  // x extent of everything
  const bool box = s.kind == ShearKind::box;
  const double upper_foot_m = box ? s.plane_height_m + s.gap_m : s.gap_m;
  dem::KinematicBody upper{"upper", {}};
  upper.parts.push_back(slab("wall_minus_x", {-half_l - wall_m, -half_w, upper_foot_m},
                             {-half_l, half_w, s.wall_height_m}, kSymmetryMaterial));
  upper.parts.push_back(slab("wall_plus_x", {half_l, -half_w, upper_foot_m}, {half_l + wall_m, half_w, s.wall_height_m},
                             kSymmetryMaterial));
  upper.parts.push_back(slab("side_minus_y", {-reach_m, -half_w - kPlate_m, -kPlate_m},
                             {reach_m, -half_w, s.wall_height_m}, kSymmetryMaterial));
  upper.parts.push_back(slab("side_plus_y", {-reach_m, half_w, -kPlate_m},
                             {reach_m, half_w + kPlate_m, s.wall_height_m}, kSymmetryMaterial));
  dem::KinematicBody lower{"lower", {}};
  if (box) {
    lower.parts.push_back(
        slab("floor", {-half_l - wall_m, -half_w, -kPlate_m}, {half_l + wall_m, half_w, 0.0}, kPlateMaterial));
    lower.parts.push_back(
        slab("wall_minus_x", {-half_l - wall_m, -half_w, 0.0}, {-half_l, half_w, s.plane_height_m}, kPlateMaterial));
    lower.parts.push_back(
        slab("wall_plus_x", {half_l, -half_w, 0.0}, {half_l + wall_m, half_w, s.plane_height_m}, kPlateMaterial));
  } else {
    lower.parts.push_back(slab("plate", {-half_l - wall_m, -half_w, -kPlate_m},
                               {half_l + wall_m + s.displacement_m, half_w, 0.0}, kBucketMaterial));
  }
  b.bodies = {upper, lower};
  b.plane_z_m = box ? s.plane_height_m + 0.5 * s.gap_m : 0.0;
  b.area_m2 = s.length_m * s.width_m;
  BinBodies& f = b.fill_box;
  f.bodies = b.bodies;
  f.bin_body = b.upper_body;
  f.gate_body = b.upper_body;  // never removed: the protocol runs in bed mode
  f.bin_min_x_m = f.box_min_x_m = -half_l;
  f.bin_max_x_m = f.box_max_x_m = half_l;
  f.inner_min_y_m = -half_w;
  f.inner_max_y_m = half_w;
  f.floor_z_m = 0.0;
  f.wall_top_z_m = s.wall_height_m;
  return b;
}

}  // namespace scene
