// Strict, typed reading of a merged scene configuration.
//
//   scene::Config cfg = scene::Config::load("scenes/demo.yaml", overrides);
//   const double phi_deg = cfg.get<double>("bucket.friction_deg", 35.0, Range{0, 60}, "deg");
//   ...every reader asks for its keys...
//   cfg.reject_unused();  // any key nobody asked for is a misspelling: InputError
//
// Every failure is a scene::InputError reading
//   scenes/demo.yaml:12:3: bucket.friction_deg: expected a number in [0, 60], got "abc"
// and every key asked for is recorded (type, default, range, unit, description) so
// the documentation and the suggestions for misspelt keys come from the same schema.
#pragma once

#include <concepts>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dem/types.h"
#include "scene/config_loader.h"
#include "scene/config_range.h"

namespace scene {

template <typename T>
concept ConfigValueType =
    std::same_as<T, double> || std::same_as<T, int> || std::same_as<T, std::int64_t> ||
    std::same_as<T, std::uint64_t> || std::same_as<T, bool> || std::same_as<T, std::string> ||
    std::same_as<T, std::vector<double>> || std::same_as<T, dem::Vec3>;

// One key of the schema, as asked for by a reader.
struct KeyDoc {
  std::string path;           // "bucket.friction_deg"; list items as "walls[].friction_deg"
  std::string type;           // "number", "integer", "boolean", "string", "list of numbers", ...
  std::string default_value;  // "" when required
  std::string range;          // "[0, 60]", or the choices "operator | csv"
  std::string unit;           // "deg", "m/s", ...
  std::string description;
  bool required = false;
};

class Config {
 public:
  // Reads file (following extends:) and applies "key.path=value" overrides.
  static Config load(const std::filesystem::path& file, std::span<const std::string> overrides = {});
  // From text, for tests and built-in defaults; file_label names it in messages.
  static Config parse(std::string_view yaml_text, const std::string& file_label);
  explicit Config(LoadedConfig loaded);

  // The value at path (relative to this section), or fallback when the key is absent.
  template <ConfigValueType T>
  T get(std::string_view path, const T& fallback, Range range = {}, std::string_view unit = {},
        std::string_view description = {}) const;
  // As get, but an absent key is an error.
  template <ConfigValueType T>
  T require(std::string_view path, Range range = {}, std::string_view unit = {},
            std::string_view description = {}) const;

  // A string that must be one of choices; a near miss is suggested.
  std::string get_choice(std::string_view path, const std::string& fallback,
                         std::span<const std::string> choices, std::string_view description = {}) const;

  // A path to an existing file, resolved relative to the file the value was written in
  // (relative to the working directory when it came from the command line).
  std::optional<std::filesystem::path> get_file(std::string_view path, std::string_view description = {}) const;
  std::filesystem::path require_file(std::string_view path, std::string_view description = {}) const;
  // One path or a list of them (at least one), each resolved like get_file; each must be an
  // existing file, or with `directories` an existing directory.
  std::vector<std::filesystem::path> require_paths(std::string_view path, bool directories,
                                                   std::string_view description = {}) const;

  bool has(std::string_view path) const;
  // A view of the map at path (absent: an empty section whose gets return defaults).
  Config section(std::string_view path) const;
  // The maps of the list at path (absent: none).
  std::vector<Config> list(std::string_view path) const;

  // Where the value at path was written (the nearest enclosing map when absent).
  Origin origin(std::string_view path) const;
  // Throws InputError "origin: full.path: message" for checks a reader makes itself.
  [[noreturn]] void fail(std::string_view path, std::string_view message) const;

  // Every key present in this section that no reader asked for is an InputError
  // (all of them listed, one a line), with the closest known key suggested.
  void reject_unused() const;

  // The schema recorded so far, in the order first asked for.
  std::vector<KeyDoc> documented_keys() const;
  // Files read, base files first.
  const std::vector<std::filesystem::path>& files() const;
  // The merged tree as canonical text (keys sorted, no origins): for hashing a scene.
  std::string canonical_text() const;

 private:
  struct Shared;
  struct Lookup;
  Config(std::shared_ptr<Shared> shared, const ConfigNode* node, std::string prefix, std::string doc_prefix,
         Origin where);

  Lookup lookup(std::string_view path) const;
  std::string full_path(std::string_view path) const;
  void record(KeyDoc doc) const;
  std::optional<std::filesystem::path> resolve_file(std::string_view path, std::string_view description,
                                                    bool required) const;

  std::shared_ptr<Shared> shared_;
  const ConfigNode* node_ = nullptr;  // this section's map; null when absent
  std::string prefix_;                // "bucket", "walls[2]"
  std::string doc_prefix_;            // "bucket", "walls[]"
  Origin where_;                      // of this section, or of its nearest existing ancestor
};

}  // namespace scene
