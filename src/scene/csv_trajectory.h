// A prescribed bucket trajectory read from CSV (docs/trajectory.md):
//
//   time_s,x_m,z_m,pitch_deg
//   0,-0.30,0.04,0
//   4.5,0.05,0.05,2
//
// Poses are interpolated linearly between rows and held before the first and after the
// last row; the velocity is the slope of the current segment (zero when held).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scene/planar_pose.h"

namespace scene {

class CsvTrajectory {
 public:
  struct Knot {
    double time_s;
    PlanarPose pose;
  };

  // Throws InputError naming file:row:column and the column's name for bad content.
  static CsvTrajectory load(const std::filesystem::path& file);
  static CsvTrajectory parse(std::string_view text, const std::string& file_label);

  PlanarPose pose_at(double time_s) const;
  // slope of the segment [t_i, t_i+1) holding time_s; zero before the first and from the last knot on
  PlanarVelocity velocity_at(double time_s) const;

  double start_time_s() const { return knots_.front().time_s; }
  double end_time_s() const { return knots_.back().time_s; }
  const std::vector<Knot>& knots() const { return knots_; }

 private:
  explicit CsvTrajectory(std::vector<Knot> knots) : knots_(std::move(knots)) {}
  // index i of the segment [t_i, t_i+1) holding time_s; requires start <= time_s < end
  size_t segment_of(double time_s) const;

  std::vector<Knot> knots_;  // strictly increasing times, at least one
};

}  // namespace scene
