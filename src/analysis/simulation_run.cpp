#include "analysis/simulation_run.h"

#include <cmath>
#include <type_traits>

#include <fstream>
#include <limits>

#include "analysis/measured_csv.h"
#include "analysis/record_checks.h"
#include "scene/json_file.h"

namespace analysis {

const std::vector<std::string>& simulation_extra_columns() {
  static const std::vector<std::string> columns = {"absolute_time_s", "payload_kg", "contacts", "kinetic_energy_J",
                                                   "phase"};
  return columns;
}

namespace {

// a key's value as T; absent or null: nullopt; of another type (or not finite): an error
// naming the key. Integers must be written as integers (nlohmann would truncate 2.5).
template <typename T>
std::optional<T> optional_value(const scene::Json& object, const char* key, IssueList& issues) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  bool fits = false;
  if constexpr (std::is_same_v<T, bool>) fits = it->is_boolean();
  else if constexpr (std::is_integral_v<T>) fits = it->is_number_integer();
  else if constexpr (std::is_floating_point_v<T>) fits = it->is_number() && std::isfinite(it->template get<double>());
  else fits = it->is_string();
  if (fits) return it->template get<T>();
  issues.error(0, 0, key, std::string("unexpected value for '") + key + "'");
  return std::nullopt;
}

RunMetadata read_run_json(const std::filesystem::path& path) {
  IssueList issues(path.string());
  RunMetadata m;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    issues.error(0, 0, "", "cannot open the file (every run directory has a run.json)");
    issues.throw_if_errors();
  }
  scene::Json root;
  try {
    root = scene::Json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    issues.error(0, 0, "", "not valid JSON: " + scene::json_error_text(e));
    issues.throw_if_errors();
  }
  if (!root.is_object()) {
    issues.error(1, 0, "", "expected a JSON object");
    issues.throw_if_errors();
  }
  // a killed run (or one still running) holds the first part of a dig only
  if (optional_value<bool>(root, "complete", issues) == false)
    issues.error(0, 0, "complete",
                 "the run did not finish (\"complete\": false): finish it with bucketdem run --resume DIR");
  m.scene = optional_value<std::string>(root, "scene", issues).value_or("");
  m.scene_hash = optional_value<std::string>(root, "scene_hash", issues).value_or("");
  m.seed = optional_value<std::int64_t>(root, "seed", issues);
  m.first_contact_time_s = optional_value<double>(root, "first_contact_time_s", issues);
  if (const auto list = root.find("overrides"); list != root.end() && list->is_array())
    for (const scene::Json& item : *list) {
      if (item.is_string()) m.overrides.push_back(item.get<std::string>());
      else issues.error(0, 0, "overrides", "expected a list of \"key=value\" strings");
    }
  if (const auto pile = root.find("pile"); pile != root.end() && pile->is_object()) {
    m.pile.height_m = optional_value<double>(*pile, "height_m", issues);
    m.pile.slope_deg = optional_value<double>(*pile, "slope_deg", issues);
    m.pile.bulk_unit_weight_kN_m3 = optional_value<double>(*pile, "bulk_unit_weight_kN_m3", issues);
    m.pile.particles = optional_value<std::int64_t>(*pile, "particles", issues);
  }
  if (const auto measured = root.find("measured_metadata"); measured != root.end() && measured->is_object())
    m.initial_elevation_m = optional_value<double>(*measured, "initial_elevation_m", issues);
  issues.throw_if_errors();
  return m;
}

}  // namespace

SimulationRun load_run(const std::filesystem::path& run_dir) {
  SimulationRun run;
  run.directory = run_dir;
  if (!std::filesystem::is_directory(run_dir))
    throw ValidationError({{run_dir.string(), 0, 0, "", "not a run directory (expected forces.csv and run.json in it)",
                            ValidationIssue::Severity::error}});
  CsvReadOptions csv_options;
  csv_options.known_extra_columns = simulation_extra_columns();
  MeasuredCsv csv = read_measured_csv(run_dir / "forces.csv", csv_options);
  // the same row checks as a measurement, without the size-of-force unit checks: a
  // short or gentle run may stay below the 2 N a real dig always exceeds, and a run's
  // forces are in N by construction, however large (a grain wedged under the blade of
  // small-dig-through gave 2.04 kN, beyond the 2 kN that flags kN written as N)
  RecordCheckOptions checks;
  checks.max_plausible_force_N = std::numeric_limits<double>::infinity();
  checks.min_plausible_peak_force_N = 0.0;
  checks.min_plausible_motion_m = 0.0;
  checks.check_pitch_units = false;
  IssueList issues(csv.file);
  check_measured_record(csv, nullptr, issues, checks);
  issues.throw_if_errors();
  run.warnings = csv.warnings;
  for (const ValidationIssue& w : issues.warnings()) run.warnings.push_back(w);
  run.record = std::move(csv.record);
  run.metadata = read_run_json(run_dir / "run.json");
  return run;
}

std::optional<std::string> override_value(const RunMetadata& metadata, const std::string& key) {
  std::optional<std::string> value;  // the last one wins, as in `bucketdem run`
  for (const std::string& o : metadata.overrides)
    if (o.size() > key.size() && o.compare(0, key.size(), key) == 0 && o[key.size()] == '=')
      value = o.substr(key.size() + 1);
  return value;
}

}  // namespace analysis
