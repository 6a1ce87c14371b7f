// Reads a scene file into one merged ConfigNode tree: follows `extends:` chains
// (paths relative to the including file; cycles are errors), deep-merges maps with
// the child winning, then applies command-line `--set key.path=value` overrides.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/config_tree.h"

namespace scene {

struct LoadedConfig {
  ConfigNode root;                          // a Map
  std::vector<std::filesystem::path> files;  // every file read, base files first
};

// The reserved top-level key naming the file(s) a scene extends: a path or a list of paths.
inline constexpr std::string_view kExtendsKey = "extends";

// Throws InputError naming file:line:column for unreadable or malformed files,
// a missing extended file (at the `extends:` line) and cycles.
LoadedConfig load_config_file(const std::filesystem::path& file);

// Applies "a.b.c=value" (value parsed as a YAML scalar or flow collection) on top of root.
// Its origin in messages is "command line --set a.b.c".
void apply_config_override(ConfigNode& root, std::string_view assignment);

// load_config_file, then every override in order.
LoadedConfig load_config(const std::filesystem::path& file, std::span<const std::string> overrides);

}  // namespace scene
