// The report of `bucketdem calibrate`: JSON for machines (fitted values with sigma
// and correlation, bounds, every trial, per-record RMSE at the start and the fit),
// Markdown for people, and the calibrated scene file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/calibration.h"
#include "scene/json_file.h"

namespace analysis {

struct CalibrationReportInput {
  std::vector<std::string> measured_files;  // per record
  std::vector<std::string> scenes;          // per record
  const Calibration* calibration = nullptr;
  std::vector<std::string> simulator_scenes;  // per simulator (fitted_overrides' order)
};

scene::Json calibration_json(const CalibrationReportInput& input);
std::string calibration_markdown(const CalibrationReportInput& input);
// a scene that extends `base_scene` (simulator `simulator`'s) with the overrides every run had
// (`--set`) and the fitted values (nested keys), i.e. the model that was fitted
std::string calibrated_scene_text(const std::filesystem::path& base_scene, const std::filesystem::path& written_to,
                                  const Calibration& calibration, std::size_t simulator = 0,
                                  const std::vector<std::string>& base_overrides = {});

}  // namespace analysis
