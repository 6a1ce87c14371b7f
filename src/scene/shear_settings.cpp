#include "scene/shear_settings.h"

#include <string>

#include "scene/config_range.h"

namespace scene {

ShearSettings read_shear_settings(const Config& cfg) {
  const ShearSettings d;
  ShearSettings s;
  const Config c = cfg.section("shear");
  static const std::string kinds[] = {"box", "plate"};
  s.kind = c.get_choice("kind", "box", kinds,
                        "box: the lower half of a split box moves (phi between grains); plate: a bucket-material "
                        "plate slides under the grains (delta)") == "plate"
               ? ShearKind::plate
               : ShearKind::box;
  s.length_m = c.get<double>("length_m", d.length_m, Range::positive(), "m", "inner length of the box along x");
  s.width_m = c.get<double>("width_m", d.width_m, Range::positive(), "m", "between the frictionless side plates");
  s.height_m = c.get<double>("height_m", d.height_m, Range::positive(), "m",
                             "the grains are struck off at this height above the floor");
  s.plane_height_m = c.get<double>("plane_height_m", d.plane_height_m, Range::positive(), "m",
                                   "box: height of the shear plane above the tray floor (plate: not used)");
  s.gap_m = c.get<double>("gap_m", d.gap_m, Range::positive(), "m",
                          "gap between the lower half and the upper walls (less than the smallest grain)");
  s.wall_height_m = c.get<double>("wall_height_m", d.wall_height_m, Range::positive(), "m",
                                  "height of the upper walls above the floor (room for the drops)");
  s.speed_m_s = c.get<double>("speed_m_s", d.speed_m_s, Range::positive(), "m/s", "speed of the lower half along +x");
  s.displacement_m =
      c.get<double>("displacement_m", d.displacement_m, Range::positive(), "m", "travel of the lower half");
  s.sample_interval_s = c.get<double>("sample_interval_s", d.sample_interval_s, Range::positive(), "s",
                                      "interval of the rows of shear.csv (forces averaged over it)");
  const double floor_m = s.kind == ShearKind::box ? s.plane_height_m + s.gap_m : s.gap_m;
  if (s.kind == ShearKind::box && s.plane_height_m >= s.height_m)
    c.fail("plane_height_m", "must be below shear.height_m (grains above the plane carry the normal force)");
  if (s.height_m * 1.2 >= s.wall_height_m)
    c.fail("wall_height_m", "must exceed 1.2 x shear.height_m = " + format_number(1.2 * s.height_m) +
                                " m (the fill overshoots before the strike-off)");
  if (floor_m >= s.wall_height_m) c.fail("wall_height_m", "must be above the upper walls' foot");
  return s;
}

}  // namespace scene
