// Reading a simulation run directory (docs/run-output.md): forces.csv through
// the measured-data CSV reader (one reader for simulations and measurements),
// and the metadata of run.json (scene, seed, overrides, the pile's figures).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/record.h"
#include "analysis/validation_error.h"

namespace analysis {

// the pile as the run built it (run.json "pile")
struct PileFigures {
  std::optional<double> height_m;
  std::optional<double> slope_deg;
  std::optional<double> bulk_unit_weight_kN_m3;
  std::optional<std::int64_t> particles;
};

struct RunMetadata {
  std::string scene;
  std::string scene_hash;
  std::vector<std::string> overrides;  // "key.path=value", as given to `bucketdem run --set`
  std::optional<std::int64_t> seed;
  std::optional<double> first_contact_time_s;  // since the start of the dig
  std::optional<double> initial_elevation_m;   // measured_metadata.initial_elevation_m, when present
  PileFigures pile;
};

struct SimulationRun {
  std::filesystem::path directory;
  Record record;  // forces.csv: time 0 at first contact, the paper's signs, trajectory included
  RunMetadata metadata;
  std::vector<ValidationIssue> warnings;
};

// the simulation's own columns of forces.csv beyond the measured format
const std::vector<std::string>& simulation_extra_columns();

// Reads run_dir/forces.csv and run_dir/run.json. Throws ValidationError naming
// the file (and row/column for the CSV, the key for run.json).
SimulationRun load_run(const std::filesystem::path& run_dir);

// The value a run was given for a scene key with --set, if any ("soil.density_kg_m3").
std::optional<std::string> override_value(const RunMetadata& metadata, const std::string& key);

}  // namespace analysis
