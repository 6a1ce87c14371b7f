#include "scene/prototype_library.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "scene/input_error.h"

namespace scene {
namespace {

// a prototype's hull is found by brute force over its points
constexpr std::size_t kMaxPrototypePoints = 64;

[[noreturn]] void fail(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  const YAML::Mark m = node.Mark();
  throw InputError(file.string() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                   ": " + what);
}

}  // namespace

std::vector<dem::ParticleShape> load_prototype_library(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw InputError(file.string() + ": cannot open the prototype library");
  } catch (const YAML::ParserException& e) {
    throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap() || root.size() != 1 || !root["prototypes"] || !root["prototypes"].IsSequence())
    fail(file, root, "expected one key 'prototypes' holding a list");
  std::vector<dem::ParticleShape> out;
  std::set<std::string> names;
  for (const YAML::Node& p : root["prototypes"]) {
    if (!p.IsMap()) fail(file, p, "a prototype is a map with 'name', 'vertices' and optional 'weight'");
    for (const auto& kv : p) {
      const std::string key = kv.first.as<std::string>();
      if (key != "name" && key != "weight" && key != "vertices")
        fail(file, kv.first, "unknown key '" + key + "' (expected name, weight, vertices)");
    }
    if (!p["name"] || !p["vertices"]) fail(file, p, "a prototype needs 'name' and 'vertices'");
    const std::string name = p["name"].as<std::string>();
    if (!names.insert(name).second) fail(file, p["name"], "duplicate prototype name '" + name + "'");
    double weight = 1.0;
    if (p["weight"]) {
      try {
        weight = p["weight"].as<double>();
      } catch (const YAML::Exception&) {
        fail(file, p["weight"], "weight must be a number");
      }
      if (!(weight > 0.0) || !std::isfinite(weight)) fail(file, p["weight"], "weight must be a finite number > 0");
    }
    if (!p["vertices"].IsSequence() || p["vertices"].size() > kMaxPrototypePoints)
      fail(file, p["vertices"], "vertices is a list of at most " + std::to_string(kMaxPrototypePoints) + " points");
    std::vector<dem::Vec3> points;
    for (const YAML::Node& v : p["vertices"]) {
      if (!v.IsSequence() || v.size() != 3) fail(file, v, "a vertex is a list of three numbers [x, y, z]");
      try {
        points.emplace_back(v[0].as<double>(), v[1].as<double>(), v[2].as<double>());
      } catch (const YAML::Exception&) {
        fail(file, v, "a vertex is a list of three numbers [x, y, z]");
      }
      if (!points.back().allFinite()) fail(file, v, "a vertex's coordinates must be finite numbers");
    }
    try {
      out.push_back(dem::make_particle_shape(name, points, weight));
    } catch (const dem::GeometryError& e) {
      fail(file, p["vertices"], "prototype '" + name + "': " + e.what());
    }
  }
  if (out.empty()) fail(file, root, "the library holds no prototypes");
  return out;
}

}  // namespace scene
