#include "scene/config_tree.h"

#include "scene/input_error.h"

namespace scene {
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

ConfigNode config_from_yaml(const YAML::Node& yaml, const std::string& file) {
  ConfigNode node;
  node.origin = origin_of(yaml, file);
  node.key_origin = node.origin;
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
      for (const YAML::Node& item : yaml) node.items.push_back(config_from_yaml(item, file));
      break;
    case YAML::NodeType::Map:
      node.kind = ConfigNode::Kind::Map;
      for (const auto& kv : yaml) {
        const Origin key_origin = origin_of(kv.first, file);
        if (!kv.first.IsScalar())
          throw InputError(key_origin.describe() + ": a key must be a plain name, not a list or map");
        const std::string key = kv.first.Scalar();
        if (const ConfigNode* earlier = node.find(key))
          throw InputError(key_origin.describe() + ": " + key + ": duplicate key (first written at " +
                           earlier->key_origin.describe() + ")");
        ConfigNode child = config_from_yaml(kv.second, file);
        child.key_origin = key_origin;
        // a key with no value has no position of its own: point at the key
        if (child.kind == ConfigNode::Kind::Null) child.origin = key_origin;
        node.members.emplace_back(key, std::move(child));
      }
      break;
  }
  return node;
}

void merge_config(ConfigNode& base, ConfigNode overlay) {
  if (base.kind != ConfigNode::Kind::Map || overlay.kind != ConfigNode::Kind::Map) {
    base = std::move(overlay);
    return;
  }
  for (auto& [key, child] : overlay.members) {
    if (ConfigNode* existing = base.find(key)) {
      merge_config(*existing, std::move(child));
    } else {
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
