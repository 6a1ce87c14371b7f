#include "scene/config_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>

#include "scene/input_error.h"

namespace scene {
namespace {

namespace fs = std::filesystem;

// a scene is a few hundred lines; a bigger file is refused before YAML parses it
constexpr std::uintmax_t kMaxSceneFileBytes = 4 << 20;

ConfigNode parse_yaml_file(const fs::path& file) {
  const std::string name = file.string();
  if (!fs::is_regular_file(file)) throw InputError(name + ": cannot open the file (it does not exist or is not a file)");
  if (fs::file_size(file) > kMaxSceneFileBytes)
    throw InputError(name + ": " + std::to_string(fs::file_size(file)) + " bytes; a scene file may have " +
                     std::to_string(kMaxSceneFileBytes));
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAllFromFile(name);
  } catch (const YAML::BadFile&) {
    throw InputError(name + ": cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1)
    throw InputError(name + ":" + std::to_string(documents[1].Mark().line + 1) +
                     ": a second YAML document (after ---); a scene file holds one");
  ConfigNode root = config_from_yaml(documents.empty() ? YAML::Node() : documents.front(), name);
  if (root.kind == ConfigNode::Kind::Null) {
    root.kind = ConfigNode::Kind::Map;  // an empty file is an empty scene
    root.origin = Origin{name, 1, 1, {}};
  }
  if (root.kind != ConfigNode::Kind::Map)
    throw InputError(root.origin.describe() + ": the top level of a scene file must be a map of keys, got " +
                     root.kind_name());
  return root;
}

// the `extends:` entries of a file, each with where it was written
std::vector<std::pair<std::string, Origin>> take_extends(ConfigNode& root) {
  std::vector<std::pair<std::string, Origin>> parents;
  auto it = std::find_if(root.members.begin(), root.members.end(),
                         [](const auto& m) { return m.first == kExtendsKey; });
  if (it == root.members.end()) return parents;
  const ConfigNode& value = it->second;
  auto take_scalar = [&](const ConfigNode& n) {
    if (n.kind != ConfigNode::Kind::Scalar || n.scalar.empty())
      throw InputError(n.origin.describe() + ": extends: expected a file path or a list of file paths, got " +
                       n.kind_name());
    parents.emplace_back(n.scalar, n.origin);
  };
  if (value.kind == ConfigNode::Kind::Sequence) {
    for (const ConfigNode& item : value.items) take_scalar(item);
  } else {
    take_scalar(value);
  }
  root.members.erase(it);
  return parents;
}

void load_recursive(const fs::path& file, std::vector<fs::path>& chain, LoadedConfig& out, ConfigNode& merged) {
  ConfigNode root = parse_yaml_file(file);
  const auto parents = take_extends(root);
  chain.push_back(fs::weakly_canonical(file));
  ConfigNode base;
  base.kind = ConfigNode::Kind::Map;
  base.origin = root.origin;
  for (const auto& [relative, where] : parents) {
    const fs::path parent = (file.parent_path() / relative).lexically_normal();
    if (!fs::is_regular_file(parent))
      throw InputError(where.describe() + ": extends: cannot open '" + relative + "' (looked for " +
                       parent.string() + ")");
    const fs::path canonical = fs::weakly_canonical(parent);
    if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
      std::string cycle;
      for (const fs::path& p : chain) cycle += p.filename().string() + " -> ";
      throw InputError(where.describe() + ": extends: cycle of included files: " + cycle +
                       parent.filename().string());
    }
    load_recursive(parent, chain, out, base);
  }
  chain.pop_back();
  out.files.push_back(file);
  merge_config(base, std::move(root));
  merge_config(merged, std::move(base));
}

bool valid_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
}

}  // namespace

LoadedConfig load_config_file(const fs::path& file) {
  LoadedConfig out;
  out.root.kind = ConfigNode::Kind::Map;
  out.root.origin = Origin{file.lexically_normal().string(), 1, 1, {}};
  std::vector<fs::path> chain;
  load_recursive(file.lexically_normal(), chain, out, out.root);
  return out;
}

void apply_config_override(ConfigNode& root, std::string_view assignment) {
  const size_t eq = assignment.find('=');
  const std::string shown = "command line --set " + std::string(assignment);
  if (eq == std::string_view::npos) throw InputError(shown + ": expected key.path=value");
  const std::string path(assignment.substr(0, eq));
  const std::string text(assignment.substr(eq + 1));
  const Origin origin{{}, 0, 0, "command line --set " + path};

  std::vector<std::string> keys;
  for (size_t start = 0;;) {
    const size_t dot = path.find('.', start);
    keys.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (!valid_key(keys.back()))
      throw InputError(shown + ": '" + path + "' is not a key path (names of letters, digits, _ joined by dots)");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (keys.front() == kExtendsKey) throw InputError(shown + ": 'extends' cannot be overridden");

  ConfigNode value;
  try {
    value = config_from_yaml(YAML::Load(text), {});
  } catch (const YAML::ParserException& e) {
    throw InputError(shown + ": cannot parse the value as YAML: " + e.msg);
  } catch (const InputError& e) {
    throw InputError(shown + ": " + e.what());
  }
  set_origin_recursively(value, origin);

  ConfigNode* node = &root;
  std::string walked;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + keys[i];
    node = &node->member(keys[i], origin);
    if (node->kind == ConfigNode::Kind::Null) {
      node->kind = ConfigNode::Kind::Map;
    } else if (node->kind != ConfigNode::Kind::Map) {
      throw InputError(shown + ": " + walked + " is " + node->kind_name() + " (set at " + node->origin.describe() +
                       "), not a map");
    }
  }
  merge_config(node->member(keys.back(), origin), std::move(value));
}

LoadedConfig load_config(const fs::path& file, std::span<const std::string> overrides) {
  LoadedConfig out = load_config_file(file);
  for (const std::string& assignment : overrides) apply_config_override(out.root, assignment);
  return out;
}

}  // namespace scene
