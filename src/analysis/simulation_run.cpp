#include "analysis/simulation_run.h"

#include <cmath>
#include <type_traits>

#include <yaml-cpp/yaml.h>

#include <limits>

#include "analysis/measured_csv.h"
#include "analysis/record_checks.h"

namespace analysis {

const std::vector<std::string>& simulation_extra_columns() {
  static const std::vector<std::string> columns = {"absolute_time_s", "payload_kg", "contacts", "kinetic_energy_J",
                                                   "phase"};
  return columns;
}

namespace {

// JSON is a subset of YAML 1.2 (flow maps and lists, quoted strings), so run.json is
// read with yaml-cpp, which the analysis already uses: no second parser to install.
template <typename T>
std::optional<T> optional_value(const YAML::Node& map, const char* key, IssueList& issues) {
  const YAML::Node node = map[key];
  if (!node || node.IsNull()) return std::nullopt;
  try {
    const T value = node.as<T>();
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(value)) throw YAML::Exception(node.Mark(), "not finite");
    return value;
  } catch (const YAML::Exception&) {
    issues.error(node.Mark().line + 1, 0, key, std::string("unexpected value for '") + key + "'");
    return std::nullopt;
  }
}

RunMetadata read_run_json(const std::filesystem::path& path) {
  IssueList issues(path.string());
  RunMetadata m;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    issues.error(0, 0, "", "cannot open the file (every run directory has a run.json)");
    issues.throw_if_errors();
  } catch (const YAML::Exception& e) {
    issues.error(static_cast<std::size_t>(e.mark.line + 1), 0, "", "not valid JSON: " + e.msg);
    issues.throw_if_errors();
  }
  if (!root.IsMap()) {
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
  if (const YAML::Node list = root["overrides"]; list && list.IsSequence())
    for (const YAML::Node& item : list) {
      if (item.IsScalar()) m.overrides.push_back(item.Scalar());
      else issues.error(item.Mark().line + 1, 0, "overrides", "expected a list of \"key=value\" strings");
    }
  if (const YAML::Node pile = root["pile"]; pile && pile.IsMap()) {
    m.pile.height_m = optional_value<double>(pile, "height_m", issues);
    m.pile.slope_deg = optional_value<double>(pile, "slope_deg", issues);
    m.pile.bulk_unit_weight_kN_m3 = optional_value<double>(pile, "bulk_unit_weight_kN_m3", issues);
    m.pile.particles = optional_value<std::int64_t>(pile, "particles", issues);
  }
  if (const YAML::Node measured = root["measured_metadata"]; measured && measured.IsMap())
    m.initial_elevation_m = optional_value<double>(measured, "initial_elevation_m", issues);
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
