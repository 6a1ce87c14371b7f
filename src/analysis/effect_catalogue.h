// The catalogue of candidate causes of a disagreement between a simulation and a
// load-cell record (issue 4). Names are fixed: users and scripts refer to them.
//
// Physical effects change the simulated physics and need re-simulation; each
// enters the model through one scene key given to `bucketdem run --set`.
// Instrumental effects act on the recorded forces (instrumental_effects.h) and
// are fitted without re-simulation. docs/analysis.md has the table.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace analysis {

enum class EffectKind { physical, instrumental };

// the catalogue's effects; their names (effect_name) are what the CLI, scene keys and
// reports use
enum class Effect {
  particle_size,
  interface_friction,
  rolling_resistance,
  density,
  bucket_geometry,
  bin_width,
  sensor_offset,
  sensor_gain,
  time_lag,
  spikes,
};

// "particle_size", ...: the one table of the names
std::string_view effect_name(Effect effect);
// nullopt when the name is no catalogue effect's
std::optional<Effect> effect_from_name(std::string_view name);
// name is effect's name (false for an unknown name)
bool is_effect(std::string_view name, Effect effect);

struct EffectInfo {
  Effect id;
  EffectKind kind;
  std::string meaning;      // physical meaning, one sentence
  std::string parameter;    // what the value is, e.g. "bucket-soil friction angle"
  std::string unit;         // "deg", "N", "" for a factor
  double baseline = 0.0;    // the value of the unmodified model (the scene's own for physical
                            // effects is read from the scene; this is the shipped default)
  double min = 0.0, max = 0.0;  // range a fit may take
  std::vector<double> probe_values;  // where a screening simulates (physical)
  std::string scene_key;    // physical: the `--set` key; instrumental: empty
  bool implemented = true;  // physical: does `bucketdem run` read scene_key yet?
  std::string enters;       // how it enters the model
  // the parameter is a factor on the scene's own value of scene_key (particle_size: a
  // scene of 20-40 mm grains probed at 0.7 means 14-28 mm), so its baseline is always 1
  bool relative = false;
  // the probes make other grains (particle_size: another count of other sizes), so a probe
  // run on a pile seed shares nothing with that seed's baseline run: its response is taken
  // against the runs' mean, not paired with a re-simulated reference (physical_response.h)
  bool other_grains = false;
  // no probe (nor a probe's extension outward) below this, though a fit may go on to min:
  // particle_size 0.5, since a run costs about size^-4 (grains x steps): on small-dig-through
  // 0.6 makes 840 grains and 45 s of dig, 0.4 2 983 grains and 15 min
  double probe_floor = -std::numeric_limits<double>::infinity();
  std::string name{};  // effect_name(id), e.g. "interface_friction"
  std::string scene_value(double value) const;  // the --set value, e.g. "0.5" (bucket_geometry: a file)
};

const std::vector<EffectInfo>& effect_catalogue();
// nullptr when unknown
const EffectInfo* find_effect(std::string_view name);
// "unknown effect 'x' (known: ...)" with the closest name suggested
std::string unknown_effect_message(std::string_view name);

// NAME=VALUE or NAME.COMPONENT=VALUE (sensor_offset.fx=3); COMPONENT is fx, fz or fy.
struct EffectAssignment {
  std::string name;
  std::string component;  // empty: all components (sensor_offset only)
  double value = 0.0;
  std::string text;       // as given, for messages and metadata
};
// Throws std::invalid_argument with a message naming the assignment.
EffectAssignment parse_effect_assignment(std::string_view text);

// the `--set` override for a physical effect at a value: "contact.particle_bucket.friction_deg=25";
// a relative effect writes value x scene_value, the scene's own value of the key
std::string scene_override(const EffectInfo& effect, double value, double scene_value = 1.0);

// A physical parameter's value in the model a run was made from: for a relative
// effect 1, otherwise the scene's value of the key (scene_values: effect name ->
// the scene's value of its key; absent: the catalogue's baseline).
double model_value(const EffectInfo& effect, std::span<const std::pair<std::string, double>> scene_values);
// the scene's own value of the effect's key (1 for an absent relative key's default)
double scene_key_value(const EffectInfo& effect, std::span<const std::pair<std::string, double>> scene_values);
// The values a screening simulates: the catalogue's probes, taken as factors for a
// relative effect and shifted by (model value - catalogue baseline) otherwise, kept
// inside [min, max]; a probe that lands on the model's value or another probe is dropped.
std::vector<double> probe_values_for(const EffectInfo& effect, double model_value);

}  // namespace analysis
