#include "scene/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scene/closest_name.h"
#include "scene/input_error.h"

namespace scene {

namespace fs = std::filesystem;

struct Config::Shared {
  LoadedConfig loaded;
  std::vector<KeyDoc> docs;
};

struct Config::Lookup {
  const ConfigNode* node = nullptr;  // null when absent
  Origin nearest;                    // the value's origin, or the nearest existing ancestor's
};

namespace {

// unknown keys named one per line; beyond these only their number
constexpr std::size_t kMaxReportedUnknownKeys = 20;

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> keys;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    keys.emplace_back(path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return keys;
}

std::string join(std::string_view prefix, std::string_view path) {
  if (prefix.empty()) return std::string(path);
  if (path.empty()) return std::string(prefix);
  return std::string(prefix) + "." + std::string(path);
}

[[noreturn]] void fail_at(const Origin& where, const std::string& path, const std::string& message) {
  throw InputError(where.describe() + ": " + path + ": " + message);
}

template <typename T>
std::string type_name() {
  if constexpr (std::same_as<T, double>) return "number";
  else if constexpr (std::same_as<T, bool>) return "boolean";
  else if constexpr (std::same_as<T, std::string>) return "string";
  else if constexpr (std::same_as<T, std::vector<double>>) return "list of numbers";
  else if constexpr (std::same_as<T, dem::Vec3>) return "[x, y, z]";
  else return "integer";
}

template <typename T>
std::string expected_phrase(const Range& range) {
  const std::string in = range.is_any() ? "" : " in " + range.describe();
  if constexpr (std::same_as<T, double>) return "a number" + in;
  else if constexpr (std::same_as<T, bool>) return "true or false";
  else if constexpr (std::same_as<T, std::string>) return "a string";
  else if constexpr (std::same_as<T, std::vector<double>>) return "a list of numbers" + in;
  else if constexpr (std::same_as<T, dem::Vec3>) return "a list of three numbers [x, y, z]" + in;
  else return "an integer" + in;
}

template <typename T>
std::string value_text(const T& v) {
  if constexpr (std::same_as<T, double>) return format_number(v);
  else if constexpr (std::same_as<T, bool>) return v ? "true" : "false";
  else if constexpr (std::same_as<T, std::string>) return "\"" + v + "\"";
  else if constexpr (std::same_as<T, std::vector<double>> || std::same_as<T, dem::Vec3>) {
    std::string out = "[";
    for (int i = 0; i < static_cast<int>(v.size()); ++i) out += (i ? ", " : "") + format_number(v[i]);
    return out + "]";
  } else return std::to_string(v);
}

// A plain (unquoted) scalar read as a finite number, or nothing.
std::optional<double> plain_number(const ConfigNode& n) {
  if (n.kind != ConfigNode::Kind::Scalar || n.quoted) return std::nullopt;
  double v = 0.0;
  if (!YAML::convert<double>::decode(YAML::Node(n.scalar), v) || !std::isfinite(v)) return std::nullopt;
  return v;
}

template <typename T>
T convert(const ConfigNode& n, const std::string& path, const Range& range) {
  auto wrong = [&](const ConfigNode& at, const std::string& at_path) -> void {
    fail_at(at.origin, at_path, "expected " + expected_phrase<T>(range) + ", got " + at.kind_name());
  };
  if constexpr (std::same_as<T, double>) {
    const auto v = plain_number(n);
    if (!v || !range.contains(*v)) wrong(n, path);
    return *v;
  } else if constexpr (std::same_as<T, bool>) {
    bool v = false;
    if (n.kind != ConfigNode::Kind::Scalar || n.quoted || !YAML::convert<bool>::decode(YAML::Node(n.scalar), v))
      wrong(n, path);
    return v;
  } else if constexpr (std::same_as<T, std::string>) {
    if (n.kind != ConfigNode::Kind::Scalar) wrong(n, path);
    return n.scalar;
  } else if constexpr (std::same_as<T, std::vector<double>> || std::same_as<T, dem::Vec3>) {
    if (n.kind != ConfigNode::Kind::Sequence) wrong(n, path);
    if constexpr (std::same_as<T, dem::Vec3>) {
      if (n.items.size() != 3) wrong(n, path);
    }
    T out;
    if constexpr (std::same_as<T, std::vector<double>>) out.resize(n.items.size());
    for (size_t i = 0; i < n.items.size(); ++i) {
      const auto v = plain_number(n.items[i]);
      if (!v || !range.contains(*v))
        fail_at(n.items[i].origin, path + "[" + std::to_string(i) + "]",
                "expected a number" + (range.is_any() ? "" : " in " + range.describe()) + ", got " +
                    n.items[i].kind_name());
      out[static_cast<int>(i)] = *v;
    }
    return out;
  } else {
    // integers: whole numbers only, no silent truncation of 2.5
    std::int64_t v = 0;
    const bool negative = !n.scalar.empty() && n.scalar[0] == '-';
    if (n.kind != ConfigNode::Kind::Scalar || n.quoted ||
        !YAML::convert<std::int64_t>::decode(YAML::Node(n.scalar), v))
      wrong(n, path);
    if constexpr (std::same_as<T, std::uint64_t>) {
      if (negative) wrong(n, path);
    }
    if (!range.contains(static_cast<double>(v))) wrong(n, path);
    if constexpr (std::same_as<T, int>) {
      if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) wrong(n, path);
    }
    return static_cast<T>(v);
  }
}

void mark_used_recursively(const ConfigNode& n) {
  n.used = true;
  for (const ConfigNode& item : n.items) mark_used_recursively(item);
  for (const auto& m : n.members) mark_used_recursively(m.second);
}

void canonical(const ConfigNode& n, int indent, std::ostringstream& out) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  switch (n.kind) {
    case ConfigNode::Kind::Null: out << "~\n"; break;
    case ConfigNode::Kind::Scalar: out << (n.quoted ? "\"" + n.scalar + "\"" : n.scalar) << "\n"; break;
    case ConfigNode::Kind::Sequence:
      out << "\n";
      for (const ConfigNode& item : n.items) {
        out << pad << "- ";
        canonical(item, indent + 2, out);
      }
      break;
    case ConfigNode::Kind::Map: {
      out << "\n";
      std::vector<const std::pair<std::string, ConfigNode>*> sorted;
      for (const auto& m : n.members) sorted.push_back(&m);
      std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->first < b->first; });
      for (const auto* m : sorted) {
        out << pad << m->first << ": ";
        canonical(m->second, indent + 2, out);
      }
      break;
    }
  }
}

// doc path of the parent of a doc path ("" at the top)
std::string parent_of(const std::string& doc_path) {
  const size_t dot = doc_path.rfind('.');
  return dot == std::string::npos ? std::string() : doc_path.substr(0, dot);
}

}  // namespace

Config::Config(LoadedConfig loaded) : shared_(std::make_shared<Shared>()) {
  shared_->loaded = std::move(loaded);
  node_ = &shared_->loaded.root;
  where_ = node_->origin;
  node_->used = true;
}

Config::Config(std::shared_ptr<Shared> shared, const ConfigNode* node, std::string prefix, std::string doc_prefix,
               Origin where)
    : shared_(std::move(shared)),
      node_(node),
      prefix_(std::move(prefix)),
      doc_prefix_(std::move(doc_prefix)),
      where_(std::move(where)) {}

Config Config::load(const fs::path& file, std::span<const std::string> overrides) {
  return Config(load_config(file, overrides));
}

Config Config::parse(std::string_view yaml_text, const std::string& file_label) {
  LoadedConfig loaded;
  try {
    loaded.root = config_from_yaml(YAML::Load(std::string(yaml_text)), file_label);
  } catch (const YAML::ParserException& e) {
    throw InputError(file_label + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  if (loaded.root.kind == ConfigNode::Kind::Null) loaded.root.kind = ConfigNode::Kind::Map;
  if (loaded.root.kind != ConfigNode::Kind::Map)
    throw InputError(loaded.root.origin.describe() + ": the top level must be a map of keys");
  return Config(std::move(loaded));
}

std::string Config::full_path(std::string_view path) const { return join(prefix_, path); }

Config::Lookup Config::lookup(std::string_view path) const {
  Lookup out{nullptr, where_};
  const ConfigNode* cur = node_;
  std::string walked = prefix_;
  for (const std::string& key : split_path(path)) {
    if (cur == nullptr) return {nullptr, out.nearest};
    if (cur->kind == ConfigNode::Kind::Null) return {nullptr, cur->origin};
    if (cur->kind != ConfigNode::Kind::Map)
      fail_at(cur->origin, walked, "expected a map of keys (to look up '" + key + "'), got " + cur->kind_name());
    cur->used = true;
    out.nearest = cur->origin;
    walked = join(walked, key);
    cur = cur->find(key);
  }
  if (cur) out.nearest = cur->origin;
  out.node = cur;
  return out;
}

void Config::record(KeyDoc doc) const {
  auto& docs = shared_->docs;
  const bool known = std::any_of(docs.begin(), docs.end(), [&](const KeyDoc& d) { return d.path == doc.path; });
  if (!known) docs.push_back(std::move(doc));
}

template <ConfigValueType T>
T Config::get(std::string_view path, const T& fallback, Range range, std::string_view unit,
              std::string_view description) const {
  record({join(doc_prefix_, path), type_name<T>(), value_text(fallback), range.describe(), std::string(unit),
          std::string(description), false});
  const Lookup found = lookup(path);
  if (!found.node) return fallback;
  found.node->used = true;
  mark_used_recursively(*found.node);
  return convert<T>(*found.node, full_path(path), range);
}

template <ConfigValueType T>
T Config::require(std::string_view path, Range range, std::string_view unit, std::string_view description) const {
  record({join(doc_prefix_, path), type_name<T>(), "", range.describe(), std::string(unit), std::string(description),
          true});
  const Lookup found = lookup(path);
  if (!found.node)
    fail_at(found.nearest, full_path(path), "missing required key (" + expected_phrase<T>(range) + ")");
  mark_used_recursively(*found.node);
  return convert<T>(*found.node, full_path(path), range);
}

#define BUCKETDEM_INSTANTIATE_CONFIG(T)                                                                   \
  template T Config::get<T>(std::string_view, const T&, Range, std::string_view, std::string_view) const; \
  template T Config::require<T>(std::string_view, Range, std::string_view, std::string_view) const;
BUCKETDEM_INSTANTIATE_CONFIG(double)
BUCKETDEM_INSTANTIATE_CONFIG(int)
BUCKETDEM_INSTANTIATE_CONFIG(std::int64_t)
BUCKETDEM_INSTANTIATE_CONFIG(std::uint64_t)
BUCKETDEM_INSTANTIATE_CONFIG(bool)
BUCKETDEM_INSTANTIATE_CONFIG(std::string)
BUCKETDEM_INSTANTIATE_CONFIG(std::vector<double>)
BUCKETDEM_INSTANTIATE_CONFIG(dem::Vec3)
#undef BUCKETDEM_INSTANTIATE_CONFIG

std::string Config::get_choice(std::string_view path, const std::string& fallback,
                               std::span<const std::string> choices, std::string_view description) const {
  std::string listed;
  for (const std::string& c : choices) listed += (listed.empty() ? "" : " | ") + c;
  record({join(doc_prefix_, path), "string", "\"" + fallback + "\"", listed, "", std::string(description), false});
  const Lookup found = lookup(path);
  if (!found.node) return fallback;
  found.node->used = true;
  const std::string value = convert<std::string>(*found.node, full_path(path), {});
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  const std::string near = closest_name(value, choices);
  fail_at(found.node->origin, full_path(path),
          "expected one of " + listed + ", got \"" + value + "\"" + (near.empty() ? "" : " (did you mean " + near + "?)"));
}

namespace {

// a path as written at `n`, relative to the file that says it (so a scene and its assets move
// together); it must exist as a file, or as a directory
fs::path resolved_path(const ConfigNode& n, const std::string& path, bool directory) {
  const std::string text = convert<std::string>(n, path, {});
  const fs::path written(text);
  const fs::path resolved = (written.is_absolute() || n.origin.file.empty())
                                ? written
                                : (fs::path(n.origin.file).parent_path() / written).lexically_normal();
  if (directory ? !fs::is_directory(resolved) : !fs::is_regular_file(resolved))
    fail_at(n.origin, path, std::string("cannot find the ") + (directory ? "directory" : "file") + " '" + text +
                                "' (looked for " + resolved.string() + ")");
  return resolved;
}

}  // namespace

std::optional<fs::path> Config::get_file(std::string_view path, std::string_view description) const {
  return resolve_file(path, description, false);
}

fs::path Config::require_file(std::string_view path, std::string_view description) const {
  return *resolve_file(path, description, true);
}

std::optional<fs::path> Config::resolve_file(std::string_view path, std::string_view description,
                                             bool required) const {
  record({join(doc_prefix_, path), "file path", "", "", "", std::string(description), required});
  const Lookup found = lookup(path);
  if (!found.node) {
    if (required) fail_at(found.nearest, full_path(path), "missing required key (a file path)");
    return std::nullopt;
  }
  found.node->used = true;
  return resolved_path(*found.node, full_path(path), false);
}

std::vector<fs::path> Config::require_paths(std::string_view path, bool directories,
                                            std::string_view description) const {
  record({join(doc_prefix_, path), directories ? "directory path or list of them" : "file path or list of them", "",
          "", "", std::string(description), true});
  const Lookup found = lookup(path);
  const char* what = directories ? "a directory path or a list of them" : "a file path or a list of them";
  if (!found.node) fail_at(found.nearest, full_path(path), std::string("missing required key (") + what + ")");
  found.node->used = true;
  if (found.node->kind != ConfigNode::Kind::Sequence) return {resolved_path(*found.node, full_path(path), directories)};
  if (found.node->items.empty()) fail_at(found.node->origin, full_path(path), std::string("expected ") + what + ", got an empty list");
  std::vector<fs::path> out;
  for (std::size_t i = 0; i < found.node->items.size(); ++i)
    out.push_back(resolved_path(found.node->items[i], full_path(path) + "[" + std::to_string(i) + "]", directories));
  return out;
}

bool Config::has(std::string_view path) const {
  const ConfigNode* cur = node_;
  for (const std::string& key : split_path(path)) {
    if (cur == nullptr || cur->kind != ConfigNode::Kind::Map) return false;
    cur = cur->find(key);
  }
  return cur != nullptr;
}

Config Config::section(std::string_view path) const {
  const std::string doc_path = join(doc_prefix_, path);
  const Lookup found = lookup(path);
  if (!found.node) return Config(shared_, nullptr, full_path(path), doc_path, found.nearest);
  found.node->used = true;
  if (found.node->kind == ConfigNode::Kind::Null)
    return Config(shared_, nullptr, full_path(path), doc_path, found.node->origin);
  if (found.node->kind != ConfigNode::Kind::Map)
    fail_at(found.node->origin, full_path(path), "expected a map of keys, got " + found.node->kind_name());
  return Config(shared_, found.node, full_path(path), doc_path, found.node->origin);
}

std::vector<Config> Config::list(std::string_view path) const {
  record({join(doc_prefix_, path), "list of maps", "[]", "", "", "", false});
  const Lookup found = lookup(path);
  std::vector<Config> out;
  if (!found.node || found.node->kind == ConfigNode::Kind::Null) return out;
  found.node->used = true;
  if (found.node->kind != ConfigNode::Kind::Sequence)
    fail_at(found.node->origin, full_path(path), "expected a list of maps, got " + found.node->kind_name());
  for (size_t i = 0; i < found.node->items.size(); ++i) {
    const ConfigNode& item = found.node->items[i];
    const std::string item_path = full_path(path) + "[" + std::to_string(i) + "]";
    if (item.kind != ConfigNode::Kind::Map) fail_at(item.origin, item_path, "expected a map of keys, got " + item.kind_name());
    item.used = true;
    out.push_back(Config(shared_, &item, item_path, join(doc_prefix_, path) + "[]", item.origin));
  }
  return out;
}

Origin Config::origin(std::string_view path) const { return lookup(path).nearest; }

void Config::fail(std::string_view path, std::string_view message) const {
  fail_at(lookup(path).nearest, full_path(path), std::string(message));
}

void Config::reject_unused() const {
  std::vector<std::string> known;
  for (const KeyDoc& d : shared_->docs) known.push_back(d.path);

  // the names a reader asked for directly below doc_parent (keys and section names)
  auto names_below = [&](const std::string& doc_parent) {
    std::vector<std::string> names;
    const std::string lead = doc_parent.empty() ? "" : doc_parent + ".";
    for (const std::string& k : known) {
      if (k.compare(0, lead.size(), lead) != 0) continue;
      const std::string rest = k.substr(lead.size());
      const std::string first = rest.substr(0, std::min(rest.find('.'), rest.find('[')));
      if (!first.empty() && std::find(names.begin(), names.end(), first) == names.end()) names.push_back(first);
    }
    return names;
  };

  std::vector<std::string> problems;
  std::size_t unreported = 0;
  auto report = [&](const std::string& key, const ConfigNode& n, const std::string& path, const std::string& doc_path) {
    if (problems.size() == kMaxReportedUnknownKeys) return void(++unreported);
    std::string line = n.key_origin.describe() + ": " + path + ": unknown key";
    const std::string parent = parent_of(doc_path);
    const std::string near = closest_name(key, names_below(parent));
    const size_t dot = path.rfind('.');
    const std::string real_parent = dot == std::string::npos ? std::string() : path.substr(0, dot);
    if (!near.empty()) {
      line += " (did you mean " + join(real_parent, near) + "?)";
    } else {
      // the right name in the wrong section
      for (const std::string& k : known)
        if (k.size() > key.size() && k.compare(k.size() - key.size() - 1, std::string::npos, "." + key) == 0) {
          line += " (did you mean " + k + "?)";
          break;
        }
    }
    problems.push_back(line);
  };

  auto walk = [&](auto&& self, const ConfigNode& map, const std::string& path, const std::string& doc_path) -> void {
    for (const auto& [key, child] : map.members) {
      const std::string child_path = join(path, key);
      const std::string child_doc = join(doc_path, key);
      if (!child.used) {
        report(key, child, child_path, child_doc);
      } else if (child.kind == ConfigNode::Kind::Map) {
        self(self, child, child_path, child_doc);
      } else if (child.kind == ConfigNode::Kind::Sequence) {
        for (size_t i = 0; i < child.items.size(); ++i)
          if (child.items[i].kind == ConfigNode::Kind::Map)
            self(self, child.items[i], child_path + "[" + std::to_string(i) + "]", child_doc + "[]");
      }
    }
  };
  if (node_) walk(walk, *node_, prefix_, doc_prefix_);
  if (problems.empty()) return;
  std::string message;
  for (const std::string& p : problems) message += (message.empty() ? "" : "\n") + p;
  if (unreported > 0) message += "\n... and " + std::to_string(unreported) + " more unknown keys";
  throw InputError(message);
}

std::vector<KeyDoc> Config::documented_keys() const { return shared_->docs; }

const std::vector<fs::path>& Config::files() const { return shared_->loaded.files; }

std::string Config::canonical_text() const {
  std::ostringstream out;
  if (node_) canonical(*node_, 0, out);
  return out.str();
}

}  // namespace scene
