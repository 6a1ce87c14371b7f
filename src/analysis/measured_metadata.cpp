#include "analysis/measured_metadata.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <ostream>
#include <set>
#include <sstream>
#include <vector>

#include "scene/atomic_file.h"
#include "analysis/validation_error.h"
#include "scene/config_tree.h"

namespace analysis {

namespace {

const std::set<std::string> kTopLevelKeys = {
    "pile_height_m", "initial_elevation_m", "gravel", "sampling_rate_Hz", "sign_conventions",
    "slope_angle_deg", "bulk_unit_weight_kN_m3", "series", "notes", "synthetic"};
const std::set<std::string> kSignKeys = {"horizontal_force_positive", "vertical_force_positive",
                                         "lateral_force_positive"};

// yaml-cpp's marks are 0-based; people count lines from 1
std::size_t line_of(const YAML::Node& node) { return static_cast<std::size_t>(node.Mark().line + 1); }

class MetadataParser {
 public:
  MetadataParser(const YAML::Node& root, IssueList& issues) : root_(root), issues_(issues) {}

  MeasuredMetadata parse() {
    MeasuredMetadata meta;
    if (!root_.IsMap()) {
      issues_.error(0, 0, "", "expected a mapping of keys (see docs/measured-data.md)");
      return meta;
    }
    reject_unknown_keys(root_, kTopLevelKeys, "");
    meta.pile_height_m = required_number("pile_height_m", 0.0, 2.0);
    meta.initial_elevation_m = required_number("initial_elevation_m", 0.0, 2.0);
    meta.gravel = required_text("gravel");
    meta.sampling_rate_Hz = required_number("sampling_rate_Hz", 0.0, 1e5);
    meta.slope_angle_deg = optional_number("slope_angle_deg", 0.0, 90.0);
    meta.bulk_unit_weight_kN_m3 = optional_number("bulk_unit_weight_kN_m3", 5.0, 30.0);
    meta.series = optional_text(root_, "series");
    meta.notes = optional_text(root_, "notes");
    meta.synthetic = required_bool("synthetic");
    parse_signs(meta);
    return meta;
  }

 private:
  void reject_unknown_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& prefix) {
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (!allowed.count(key)) issues_.error(line_of(entry.first), 0, "", "unknown key '" + prefix + key + "'");
    }
  }

  YAML::Node present(const char* key) {
    YAML::Node node = root_[key];
    if (!node) issues_.error(0, 0, "", std::string("missing required key '") + key + "'");
    return node;
  }

  double number(const YAML::Node& node, const char* key, double lo, double hi) {
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      issues_.error(line_of(node), 0, "", std::string("'") + key + "' must be a number");
      return 0.0;
    }
    if (!(value > lo && value <= hi))
      issues_.error(line_of(node), 0, "", std::string("'") + key + "' = " + node.as<std::string>() +
                                              " is outside (" + format(lo) + ", " + format(hi) + "]");
    return value;
  }

  double required_number(const char* key, double lo, double hi) {
    YAML::Node node = present(key);
    return node ? number(node, key, lo, hi) : 0.0;
  }

  std::optional<double> optional_number(const char* key, double lo, double hi) {
    YAML::Node node = root_[key];
    if (!node || node.IsNull()) return std::nullopt;
    return number(node, key, lo, hi);
  }

  std::string required_text(const char* key) {
    YAML::Node node = present(key);
    if (!node) return {};
    if (!node.IsScalar() || node.as<std::string>().empty())
      issues_.error(line_of(node), 0, "", std::string("'") + key + "' must be a non-empty text");
    return node.IsScalar() ? node.as<std::string>() : std::string();
  }

  std::string optional_text(const YAML::Node& map, const char* key) {
    YAML::Node node = map[key];
    if (!node || node.IsNull()) return {};
    if (!node.IsScalar()) {
      issues_.error(line_of(node), 0, "", std::string("'") + key + "' must be a text");
      return {};
    }
    return node.as<std::string>();
  }

  bool required_bool(const char* key) {
    YAML::Node node = present(key);
    if (!node) return false;
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      issues_.error(line_of(node), 0, "", std::string("'") + key + "' must be true or false");
      return false;
    }
  }

  void parse_signs(MeasuredMetadata& meta) {
    YAML::Node signs = present("sign_conventions");
    if (!signs) return;
    if (!signs.IsMap()) {
      issues_.error(line_of(signs), 0, "", "'sign_conventions' must be a mapping");
      return;
    }
    reject_unknown_keys(signs, kSignKeys, "sign_conventions.");
    const std::string horizontal = required_choice(signs, "horizontal_force_positive", {"against_motion", "along_motion"});
    meta.horizontal_sign = horizontal == "along_motion" ? HorizontalSign::along_motion : HorizontalSign::against_motion;
    const std::string vertical = required_choice(signs, "vertical_force_positive", {"down", "up"});
    meta.vertical_sign = vertical == "up" ? VerticalSign::up : VerticalSign::down;
    meta.lateral_sign = optional_text(signs, "lateral_force_positive");
  }

  std::string required_choice(const YAML::Node& map, const char* key, const std::set<std::string>& choices) {
    YAML::Node node = map[key];
    if (!node) {
      issues_.error(line_of(map), 0, "", std::string("missing required key 'sign_conventions.") + key + "'");
      return *choices.begin();
    }
    const std::string value = node.IsScalar() ? node.as<std::string>() : std::string();
    if (!choices.count(value)) {
      std::string list;
      for (const std::string& c : choices) list += (list.empty() ? "" : " or ") + c;
      issues_.error(line_of(node), 0, "", std::string("'sign_conventions.") + key + "' must be " + list);
      return *choices.begin();
    }
    return value;
  }

  static std::string format(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
  }

  const YAML::Node& root_;
  IssueList& issues_;
};

}  // namespace

MeasuredMetadata parse_measured_metadata(const std::string& yaml_text, const std::string& file_label) {
  IssueList issues(file_label);
  YAML::Node root;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(yaml_text);
    if (documents.size() > 1) {
      issues.error(static_cast<std::size_t>(documents[1].Mark().line + 1), 0, "",
                   "a second YAML document (after ---): the metadata is one map");
      issues.throw_if_errors();
    }
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::ParserException& e) {
    issues.error(static_cast<std::size_t>(e.mark.line + 1), 0, "", "not valid YAML: " + e.msg);
    issues.throw_if_errors();
  }
  // the scene's conversion refuses duplicate keys (yaml-cpp keeps the first) and runaway aliases
  scene::config_from_yaml(root, file_label);
  MeasuredMetadata meta = MetadataParser(root, issues).parse();
  issues.throw_if_errors();
  return meta;
}

MeasuredMetadata read_measured_metadata(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ValidationError({{path.string(), 0, 0, "", "cannot open the metadata file",
                                   ValidationIssue::Severity::error}});
  std::stringstream text;
  text << in.rdbuf();
  return parse_measured_metadata(text.str(), path.string());
}

void write_measured_metadata(std::ostream& out, const MeasuredMetadata& meta) {
  YAML::Emitter yaml;
  yaml << YAML::BeginMap;
  yaml << YAML::Key << "pile_height_m" << YAML::Value << meta.pile_height_m;
  yaml << YAML::Key << "initial_elevation_m" << YAML::Value << meta.initial_elevation_m;
  yaml << YAML::Key << "gravel" << YAML::Value << meta.gravel;
  yaml << YAML::Key << "sampling_rate_Hz" << YAML::Value << meta.sampling_rate_Hz;
  yaml << YAML::Key << "sign_conventions" << YAML::Value << YAML::BeginMap;
  yaml << YAML::Key << "horizontal_force_positive" << YAML::Value
       << (meta.horizontal_sign == HorizontalSign::along_motion ? "along_motion" : "against_motion");
  yaml << YAML::Key << "vertical_force_positive" << YAML::Value
       << (meta.vertical_sign == VerticalSign::up ? "up" : "down");
  if (!meta.lateral_sign.empty()) yaml << YAML::Key << "lateral_force_positive" << YAML::Value << meta.lateral_sign;
  yaml << YAML::EndMap;
  if (meta.slope_angle_deg) yaml << YAML::Key << "slope_angle_deg" << YAML::Value << *meta.slope_angle_deg;
  if (meta.bulk_unit_weight_kN_m3)
    yaml << YAML::Key << "bulk_unit_weight_kN_m3" << YAML::Value << *meta.bulk_unit_weight_kN_m3;
  if (!meta.series.empty()) yaml << YAML::Key << "series" << YAML::Value << meta.series;
  if (!meta.notes.empty()) yaml << YAML::Key << "notes" << YAML::Value << meta.notes;
  yaml << YAML::Key << "synthetic" << YAML::Value << meta.synthetic;
  yaml << YAML::EndMap;
  out << yaml.c_str() << "\n";
}

void write_measured_metadata(const std::filesystem::path& path, const MeasuredMetadata& meta) {
  scene::AtomicFile file(path);
  write_measured_metadata(file.stream(), meta);
  file.commit();
}

std::filesystem::path metadata_path_for(const std::filesystem::path& csv_path) {
  std::filesystem::path meta = csv_path;
  meta.replace_extension(".meta.yaml");
  return meta;
}

}  // namespace analysis
