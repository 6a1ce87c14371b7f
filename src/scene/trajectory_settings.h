// The scene's `trajectory:` section (docs/scene-format.md): either a CSV file of
// poses or the operator model with its rates and limits.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene/config.h"
#include "scene/operator_model.h"
#include "scene/planar_pose.h"

namespace scene {

struct TrajectorySettings {
  std::string kind = "operator";            // "operator" | "csv"
  std::optional<std::filesystem::path> csv_file;  // kind csv
  PlanarPose start;                          // kind operator: the pose at t = 0
  bool start_x_auto = true;                  // start.x_m absent: placed start_clearance_m in front of the pile
  double start_clearance_m = 0.01;
  OperatorSettings operator_settings;
};

// Reads the keys under trajectory (a section of the scene). Throws InputError.
TrajectorySettings read_trajectory_settings(const Config& trajectory);

}  // namespace scene
