#include "scene/bin_settings.h"

#include <array>
#include <string>

#include "scene/config_range.h"
#include "scene/model_settings.h"

namespace scene {
namespace {

dem::KinematicPart plate(std::string name, const dem::Vec3& lo_m, const dem::Vec3& hi_m,
                         int material = kPlateMaterial) {
  return {std::move(name), box_slab(lo_m, hi_m), material};
}

}  // namespace

dem::ConvexPolyhedron box_slab(const dem::Vec3& lo_m, const dem::Vec3& hi_m) {
  std::array<dem::Vec3, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[static_cast<size_t>(k)] = dem::Vec3((k & 1) ? hi_m.x() : lo_m.x(), (k & 2) ? hi_m.y() : lo_m.y(),
                                                (k & 4) ? hi_m.z() : lo_m.z());
  return dem::ConvexPolyhedron::hull(corners);
}

BinBodies read_bin(const Config& cfg) {
  const BinSettings d;
  BinSettings s;
  const Config bin = cfg.section("bin");
  s.width_m = bin.get<double>("width_m", d.width_m, Range::positive(), "m",
                              "distance between the inner faces of the two frictional side plates (paper: 0.60)");
  s.length_m = bin.get<double>("length_m", d.length_m, Range::positive(), "m",
                               "distance between the inner faces of the two end walls");
  s.wall_height_m = bin.get<double>("wall_height_m", d.wall_height_m, Range::positive(), "m",
                                    "height of the side plates, end walls and pile box plates above the floor");
  // thick enough that a particle cannot pass through in a step; an upper bound keeps
  // a typo in mm (20 for 0.020) from building walls metres thick
  s.plate_thickness_m = bin.get<double>("plate_thickness_m", d.plate_thickness_m, Range{0.0, 0.1, false, true},
                                        "m", "thickness of every plate of the bin, floor, pile box and gate");
  s.frictionless_sides =
      bin.get<bool>("frictionless_sides", d.frictionless_sides, {}, "",
                    "side plates without friction (the half domain's mirror material): a slice of a wide bin");
  const Config box = cfg.section("pile_box");
  s.box_length_m = box.get<double>("length_m", d.box_length_m, Range::positive(), "m",
                                   "distance between the inner faces of the pile box's two plates (paper: 0.40)");
  s.box_start_x_m = box.get<double>("start_x_m", d.box_start_x_m, {}, "m",
                                    "x of the inner face of the pile box's back plate (the +x one)");

  const double t = s.plate_thickness_m;
  BinBodies out;
  out.settings = s;
  out.bin_min_x_m = -0.5 * s.length_m;  // the bin is centred on the origin in x and y
  out.bin_max_x_m = 0.5 * s.length_m;
  out.inner_min_y_m = -0.5 * s.width_m;
  out.inner_max_y_m = 0.5 * s.width_m;
  out.floor_z_m = 0.0;
  out.wall_top_z_m = s.wall_height_m;
  out.box_max_x_m = s.box_start_x_m;
  out.box_min_x_m = s.box_start_x_m - s.box_length_m;

  // both box plates, thickness included, must stand inside the bin (between the end walls)
  if (out.box_max_x_m + t > out.bin_max_x_m)
    box.fail("start_x_m", std::string("the pile box's back plate (x from ") + format_number(out.box_max_x_m) +
                              " to " + format_number(out.box_max_x_m + t) + " m) reaches past the end wall at x = " +
                              format_number(out.bin_max_x_m) + " m (bin.length_m / 2)");
  if (out.box_min_x_m - t < out.bin_min_x_m)
    box.fail("start_x_m", std::string("the gate (x from ") + format_number(out.box_min_x_m - t) + " to " +
                              format_number(out.box_min_x_m) + " m, start_x_m - length_m) reaches past the end wall at x = " +
                              format_number(out.bin_min_x_m) + " m (-bin.length_m / 2)");

  // Slabs that touch but never overlap: the floor runs under everything, the side plates
  // run the full length outside the end walls, the end walls and box plates span the gap.
  const double x0 = out.bin_min_x_m, x1 = out.bin_max_x_m;
  const double y0 = out.inner_min_y_m, y1 = out.inner_max_y_m;
  const double h = s.wall_height_m;
  dem::KinematicBody body{"bin", {}};
  body.parts.push_back(plate("floor", {x0 - t, y0 - t, -t}, {x1 + t, y1 + t, 0.0}));
  const int side = s.frictionless_sides ? kSymmetryMaterial : kPlateMaterial;
  body.parts.push_back(plate("side_minus_y", {x0 - t, y0 - t, 0.0}, {x1 + t, y0, h}, side));
  body.parts.push_back(plate("side_plus_y", {x0 - t, y1, 0.0}, {x1 + t, y1 + t, h}, side));
  body.parts.push_back(plate("end_minus_x", {x0 - t, y0, 0.0}, {x0, y1, h}));
  body.parts.push_back(plate("end_plus_x", {x1, y0, 0.0}, {x1 + t, y1, h}));
  // the back plate never moves: part of the static bin
  body.parts.push_back(plate("pile_box_back", {out.box_max_x_m, y0, 0.0}, {out.box_max_x_m + t, y1, h}));
  dem::KinematicBody gate{"gate", {}};
  gate.parts.push_back(plate("gate", {out.box_min_x_m - t, y0, 0.0}, {out.box_min_x_m, y1, h}));
  out.bodies = {std::move(body), std::move(gate)};
  out.bin_body = 0;
  out.gate_body = 1;
  return out;
}

}  // namespace scene
