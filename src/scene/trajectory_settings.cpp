#include "scene/trajectory_settings.h"

#include <array>
#include <numbers>

namespace scene {

TrajectorySettings read_trajectory_settings(const Config& t) {
  constexpr double kRad = std::numbers::pi / 180.0;
  static const std::array<std::string, 2> kinds{"operator", "csv"};
  TrajectorySettings out;
  out.kind = t.get_choice("kind", "operator", kinds, "where the bucket's motion comes from");
  const bool csv = out.kind == "csv";
  // an operator run still checks a file it inherits (a csv scene switched by --set trajectory.kind=operator)
  if (csv || t.has("file")) out.csv_file = t.require_file("file", "CSV of time_s,x_m,z_m,pitch_deg (docs/trajectory.md)");
  // a csv run does not use start and operator, but still checks them: a scene that extends
  // an operator scene (base.yaml) inherits both and cannot remove them
  const Config start = t.section("start");
  out.start_x_auto = !start.has("x_m");
  out.start.x_m = start.get<double>("x_m", 0.0, {}, "m",
                                    "cutting edge position along the bin at t = 0; absent: just in front of the pile");
  out.start_clearance_m = start.get<double>("clearance_m", 0.01, Range::at_least(0.0), "m",
                                            "without x_m: gap between the bucket's front and the pile's toe at t = 0");
  const char* z_doc = "cutting edge height above the floor at t = 0 (the paper's h)";
  out.start.z_m = csv ? start.get<double>("z_m", 0.0, Range::at_least(0.0), "m", z_doc)
                      : start.require<double>("z_m", Range::at_least(0.0), "m", z_doc);
  out.start.pitch_rad = kRad * start.get<double>("pitch_deg", 0.0, Range{-90, 90}, "deg", "initial pitch");

  const Config op = t.section("operator");
  OperatorSettings& s = out.operator_settings;
  const OperatorSettings d;
  s.push_speed_m_s = op.get<double>("push_speed_m_s", d.push_speed_m_s, Range::positive(), "m/s",
                                    "horizontal speed of the push");
  s.force_limit_N = op.get<double>("force_limit_N", d.force_limit_N, Range::positive(), "N",
                                   "horizontal soil force that ends the push");
  s.max_push_distance_m = op.get<double>("max_push_distance_m", d.max_push_distance_m, Range::positive(), "m",
                                         "push length that ends the push if the force limit is never reached");
  s.rotate_rate_rad_s = kRad * op.get<double>("rotate_rate_deg_s", d.rotate_rate_rad_s / kRad, Range::at_least(0),
                                              "deg/s", "curl rate after the push (cutting edge up)");
  s.lift_speed_m_s = op.get<double>("lift_speed_m_s", d.lift_speed_m_s, Range::at_least(0), "m/s",
                                    "vertical speed after the push");
  s.crowd_speed_m_s = op.get<double>("crowd_speed_m_s", d.crowd_speed_m_s, Range::at_least(0), "m/s",
                                     "horizontal speed after the push while the horizontal force is under force_limit_N");
  s.max_pitch_rad = kRad * op.get<double>("max_pitch_deg", d.max_pitch_rad / kRad, Range{-90, 180}, "deg",
                                          "the curl stops at this pitch");
  s.max_lift_m = op.get<double>("max_lift_m", d.max_lift_m, Range::positive(), "m",
                                "rise after the push at which the bucket holds");
  s.separation_force_N = op.get<double>("separation_force_N", d.separation_force_N, Range::positive(), "N",
                                        "|horizontal force| below this counts as clear of the pile");
  s.separation_time_s = op.get<double>("separation_time_s", d.separation_time_s, Range::positive(), "s",
                                       "clear for this long: separated, hold");
  s.pivot_x_m = op.get<double>("pivot_x_m", d.pivot_x_m, Range{-1.0, 1.0}, "m",
                               "x of the curl's hinge in the bucket frame (the bucket turns about it)");
  s.pivot_z_m = op.get<double>("pivot_z_m", d.pivot_z_m, Range{-1.0, 1.0}, "m",
                               "z of the curl's hinge in the bucket frame");
  return out;
}

}  // namespace scene
