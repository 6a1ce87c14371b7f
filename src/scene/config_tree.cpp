#include "scene/config_tree.h"

#include <unordered_map>

#include "scene/input_error.h"

namespace scene {

ConfigNode::ConfigNode() = default;
ConfigNode::ConfigNode(const ConfigNode&) = default;
ConfigNode::ConfigNode(ConfigNode&&) noexcept = default;
ConfigNode& ConfigNode::operator=(const ConfigNode&) = default;
ConfigNode& ConfigNode::operator=(ConfigNode&&) noexcept = default;
ConfigNode::~ConfigNode() = default;

namespace {

Origin origin_of(const YAML::Node& yaml, const std::string& file) {
  const YAML::Mark m = yaml.Mark();
  Origin o;
  o.file = file;
  // yaml-cpp reports -1 for nodes it built itself
  o.line = m.line >= 0 ? m.line + 1 : 0;
  o.column = m.column >= 0 ? m.column + 1 : 0;
  return o;
}

}  // namespace

std::string Origin::describe() const {
  if (file.empty()) return note.empty() ? std::string("(unknown origin)") : note;
  std::string out = file;
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
    if (column > 0) {
      out += ':';
      out += std::to_string(column);
    }
  }
  return out;
}

const ConfigNode* ConfigNode::find(std::string_view key) const {
  for (const auto& [name, child] : members)
    if (name == key) return &child;
  return nullptr;
}

ConfigNode* ConfigNode::find(std::string_view key) {
  for (auto& [name, child] : members)
    if (name == key) return &child;
  return nullptr;
}

ConfigNode& ConfigNode::member(const std::string& key, const Origin& where) {
  if (ConfigNode* existing = find(key)) return *existing;
  ConfigNode fresh;
  fresh.key_origin = where;
  fresh.origin = where;
  members.emplace_back(key, std::move(fresh));
  return members.back().second;
}

std::string ConfigNode::kind_name() const {
  switch (kind) {
    case Kind::Null: return "nothing (null)";
    case Kind::Scalar: {
      std::string out = quoted ? "the string \"" : "\"";
      out += scalar;
      out += '"';
      return out;
    }
    case Kind::Sequence: return "a list";
    case Kind::Map: return "a map";
  }
  return "?";
}

namespace {

// What one conversion may still spend: aliases let a short file name a cycle (endless
// depth) or a node that is repeated exponentially often ("billion laughs").
struct Budget {
  const std::string& file;
  int depth = 0;
  std::size_t nodes_left = kMaxConfigNodes;
};

ConfigNode convert(const YAML::Node& yaml, Budget& budget);

// "file:line:column: " for messages; "" for a text without a file (the caller names it)
std::string where(const Origin& origin) { return origin.file.empty() ? std::string() : origin.describe() + ": "; }

void charge(const YAML::Node& yaml, Budget& budget) {
  if (budget.depth > kMaxConfigDepth)
    throw InputError(where(origin_of(yaml, budget.file)) + "nested deeper than " + std::to_string(kMaxConfigDepth) +
                     " levels (an alias that contains itself?)");
  if (budget.nodes_left == 0)
    throw InputError(where(origin_of(yaml, budget.file)) + "more than " + std::to_string(kMaxConfigNodes) +
                     " values once aliases are expanded");
  --budget.nodes_left;
}

void convert_map(const YAML::Node& yaml, ConfigNode& node, Budget& budget) {
  std::unordered_map<std::string, Origin> seen;
  for (const auto& kv : yaml) {
    const Origin key_origin = origin_of(kv.first, budget.file);
    if (!kv.first.IsScalar())
      throw InputError(where(key_origin) + "a key must be a plain name, not a list or map");
    const std::string key = kv.first.Scalar();
    if (const auto [earlier, fresh] = seen.emplace(key, key_origin); !fresh)
      throw InputError(where(key_origin) + key + ": duplicate key (first written at " + earlier->second.describe() +
                       ")");
    ConfigNode child = convert(kv.second, budget);
    child.key_origin = key_origin;
    // a key with no value has no position of its own: point at the key
    if (child.kind == ConfigNode::Kind::Null) child.origin = key_origin;
    node.members.emplace_back(key, std::move(child));
  }
}

ConfigNode convert(const YAML::Node& yaml, Budget& budget) {
  charge(yaml, budget);
  ConfigNode node;
  node.origin = origin_of(yaml, budget.file);
  node.key_origin = node.origin;
  ++budget.depth;
  switch (yaml.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      node.kind = ConfigNode::Kind::Null;
      break;
    case YAML::NodeType::Scalar:
      node.kind = ConfigNode::Kind::Scalar;
      node.scalar = yaml.Scalar();
      // yaml-cpp tags quoted scalars "!" and plain ones "?"
      node.quoted = yaml.Tag() == "!";
      break;
    case YAML::NodeType::Sequence:
      node.kind = ConfigNode::Kind::Sequence;
      for (const YAML::Node& item : yaml) node.items.push_back(convert(item, budget));
      break;
    case YAML::NodeType::Map:
      node.kind = ConfigNode::Kind::Map;
      convert_map(yaml, node, budget);
      break;
  }
  --budget.depth;
  return node;
}

}  // namespace

ConfigNode config_from_yaml(const YAML::Node& yaml, const std::string& file) {
  Budget budget{file, 0, kMaxConfigNodes};
  return convert(yaml, budget);
}

void merge_config(ConfigNode& base, ConfigNode overlay) {
  if (base.kind != ConfigNode::Kind::Map || overlay.kind != ConfigNode::Kind::Map) {
    base = std::move(overlay);
    return;
  }
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < base.members.size(); ++i) index.emplace(base.members[i].first, i);
  for (auto& [key, child] : overlay.members) {
    if (const auto it = index.find(key); it != index.end()) {
      merge_config(base.members[it->second].second, std::move(child));
    } else {
      index.emplace(key, base.members.size());
      base.members.emplace_back(key, std::move(child));
    }
  }
}

void set_origin_recursively(ConfigNode& node, const Origin& origin) {
  node.origin = origin;
  node.key_origin = origin;
  for (ConfigNode& item : node.items) set_origin_recursively(item, origin);
  for (auto& member : node.members) set_origin_recursively(member.second, origin);
}

}  // namespace scene
