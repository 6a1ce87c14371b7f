// The merged configuration tree: YAML documents from several files (a scene and
// the files it extends) and command-line overrides, deep-merged into one tree in
// which every value remembers where it was written, so that messages can point at
// the right file and line after merging.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace scene {

// Where a key or value was written: a file position, or a note such as
// "command line --set bucket.friction_deg".
struct Origin {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
  std::string note;

  // "file:line:column", or the note when there is no file
  std::string describe() const;
};

struct ConfigNode {
  enum class Kind { Null, Scalar, Sequence, Map };

  Kind kind = Kind::Null;
  std::string scalar;  // text of a scalar, as written
  bool quoted = false;  // the scalar was quoted (so it is a string, never a number)
  std::vector<ConfigNode> items;                           // Sequence
  std::vector<std::pair<std::string, ConfigNode>> members;  // Map, in file order
  Origin origin;      // of the value
  Origin key_origin;  // of the key naming this value in its parent map
  mutable bool used = false;  // set by the reader; unused entries are unknown keys

  // defined where ConfigNode is complete: clang (the fuzz build) cannot make them here,
  // inside the class, for the vector of pairs that holds it
  ConfigNode();
  ConfigNode(const ConfigNode&);
  ConfigNode(ConfigNode&&) noexcept;
  ConfigNode& operator=(const ConfigNode&);
  ConfigNode& operator=(ConfigNode&&) noexcept;
  ~ConfigNode();

  const ConfigNode* find(std::string_view key) const;
  ConfigNode* find(std::string_view key);
  // the member named key, appended as Null if absent
  ConfigNode& member(const std::string& key, const Origin& key_origin);

  // "a number", "a map", ... for messages
  std::string kind_name() const;
};

// Limits of one converted document, aliases expanded: its depth and its number of values.
inline constexpr int kMaxConfigDepth = 64;
inline constexpr std::size_t kMaxConfigNodes = 100000;

// Converts a parsed YAML document; duplicate keys, non-scalar keys and a document beyond
// the limits above are InputErrors. Linear in the number of values.
ConfigNode config_from_yaml(const YAML::Node& yaml, const std::string& file);

// Deep merge: maps are merged key by key, anything else in overlay replaces base.
// Linear in the number of keys.
void merge_config(ConfigNode& base, ConfigNode overlay);

// Sets the origin of node and everything below it.
void set_origin_recursively(ConfigNode& node, const Origin& origin);

}  // namespace scene
