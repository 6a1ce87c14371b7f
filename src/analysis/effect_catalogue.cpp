#include "analysis/effect_catalogue.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "scene/closest_name.h"
#include "scene/data_dir.h"

namespace analysis {

namespace {

constexpr std::array<std::pair<Effect, std::string_view>, 10> kEffectNames{{
    {Effect::particle_size, "particle_size"},
    {Effect::interface_friction, "interface_friction"},
    {Effect::rolling_resistance, "rolling_resistance"},
    {Effect::density, "density"},
    {Effect::bucket_geometry, "bucket_geometry"},
    {Effect::bin_width, "bin_width"},
    {Effect::sensor_offset, "sensor_offset"},
    {Effect::sensor_gain, "sensor_gain"},
    {Effect::time_lag, "time_lag"},
    {Effect::spikes, "spikes"},
}};

}  // namespace

std::string_view effect_name(Effect effect) {
  for (const auto& [e, name] : kEffectNames)
    if (e == effect) return name;
  throw std::logic_error("effect_name: an Effect without a name");
}

std::optional<Effect> effect_from_name(std::string_view name) {
  for (const auto& [e, n] : kEffectNames)
    if (n == name) return e;
  return std::nullopt;
}

bool is_effect(std::string_view name, Effect effect) { return effect_from_name(name) == effect; }

std::string EffectInfo::scene_value(double value) const {
  // a choice between two files, not a number
  if (id == Effect::bucket_geometry)
    return (scene::asset_dir() / (value < 0.5 ? "bucket.obj" : "bucket_curved_teeth.obj")).string();
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

namespace {

std::vector<EffectInfo> named(std::vector<EffectInfo> effects) {
  for (EffectInfo& e : effects) e.name = std::string(effect_name(e.id));
  return effects;
}

}  // namespace

const std::vector<EffectInfo>& effect_catalogue() {
  // Probe values: two either side of the baseline, far enough apart for the response
  // to stand out of the replicate scatter, inside the range so no probe run fails.
  static const std::vector<EffectInfo> catalogue = named({
      {Effect::particle_size, EffectKind::physical,
       "the simulated gravel is coarser or finer than the real one (the paper's cause: particles 3x the "
       "real size make the vertical force too negative during penetration)",
       "factor on every size of the grain size distribution (D50 scale)", "", 1.0, 0.3, 1.5, {0.6, 1.3},
       "soil.size_scale", true,
       "multiplies each size_m of soil.gsd (on top of the scene's own soil.size_scale); fewer, larger particles "
       "for a factor > 1",
       true, true, 0.5},
      {Effect::interface_friction, EffectKind::physical,
       "bucket-soil friction differs from the particles' 35 deg the paper assumed", "bucket-soil friction angle",
       "deg", 35.0, 5.0, 50.0, {25.0, 45.0}, "contact.particle_bucket.friction_deg", true,
       "Coulomb limit of the particle-bucket contacts (material 2)"},
      {Effect::rolling_resistance, EffectKind::physical,
       "a proxy for angularity: rounder simulated particles roll where real ones interlock",
       "rolling resistance coefficient", "", 0.0, 0.0, 0.3, {0.05, 0.15},
       "contact.particle_particle.rolling_resistance", true,
       "an elastic-plastic rolling torque, at most mu_r * F_n * d/2, on particle-particle contacts "
       "(docs/contact-law.md)"},
      {Effect::density, EffectKind::physical, "the solid density of the gravel differs from the model's",
       "solid density of the particles", "kg/m^3", 2400.0, 1500.0, 3200.0, {2000.0, 2800.0},
       "soil.density_kg_m3", true,
       "mass of every particle; scales gravity loads (and the pile's bulk unit weight) by rho/rho0"},
      {Effect::bucket_geometry, EffectKind::physical,
       "the real bucket is curved and has teeth; the model's is five flat plates",
       "bucket mesh (0: assets/bucket.obj, 1: assets/bucket_curved_teeth.obj)", "", 0.0, 0.0, 1.0, {1.0},
       "bucket.mesh", true, "the bucket's surface mesh, a second asset file (scripts/make_curved_bucket.py)"},
      {Effect::bin_width, EffectKind::physical, "the bin's side walls confine the pile more or less than in the model",
       "width between the bin's side plates", "m", 0.60, 0.30, 1.25, {0.45, 0.80}, "bin.width_m", true,
       "the frictional side plates' spacing; the pile fills the width"},
      {Effect::sensor_offset, EffectKind::instrumental, "a load cell's zero is off (not tared, drift)",
       "offset per force component (sensor_offset.fx=, .fz=, .fy=; plain sensor_offset= for all)", "N", 0.0,
       -50.0, 50.0, {}, "", true, "measured = true + offset"},
      {Effect::sensor_gain, EffectKind::instrumental, "the load cells' calibration factor is off",
       "one factor on all force components", "", 1.0, 0.5, 1.5, {}, "", true, "measured = gain x true"},
      {Effect::time_lag, EffectKind::instrumental,
       "the force record and the trajectory record are not synchronised", "delay of the forces", "s", 0.0, -0.5,
       0.5, {}, "", true, "measured(t) = true(t - lag); trajectory unchanged"},
      {Effect::spikes, EffectKind::instrumental, "sharp spikes from the rig's hydraulic vibration",
       "number of spikes", "", 0.0, 0.0, 1000.0, {}, "", true,
       "added samples far from their neighbours; removed by the Hampel filter in preprocessing"},
  });
  return catalogue;
}

const EffectInfo* find_effect(std::string_view name) {
  for (const EffectInfo& e : effect_catalogue())
    if (e.name == name) return &e;
  return nullptr;
}

std::string unknown_effect_message(std::string_view name) {
  std::vector<std::string> names;
  std::string list;
  for (const EffectInfo& e : effect_catalogue()) {
    names.push_back(e.name);
    list += (list.empty() ? "" : ", ") + e.name;
  }
  std::string message = "unknown effect '" + std::string(name) + "'";
  if (const std::string near = scene::closest_name(name, names); !near.empty())
    message += " (did you mean " + near + "?)";
  return message + "; known: " + list;
}

EffectAssignment parse_effect_assignment(std::string_view text) {
  EffectAssignment a;
  a.text = std::string(text);
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos)
    throw std::invalid_argument("--effect " + a.text + ": expected NAME=VALUE, e.g. sensor_gain=1.1");
  std::string_view name = text.substr(0, equals);
  const std::string_view value = text.substr(equals + 1);
  if (const std::size_t dot = name.find('.'); dot != std::string_view::npos) {
    a.component = std::string(name.substr(dot + 1));
    name = name.substr(0, dot);
  }
  a.name = std::string(name);
  const EffectInfo* effect = find_effect(a.name);
  if (!effect) throw std::invalid_argument("--effect " + a.text + ": " + unknown_effect_message(a.name));
  if (!a.component.empty() && (effect->id != Effect::sensor_offset ||
                               (a.component != "fx" && a.component != "fz" && a.component != "fy")))
    throw std::invalid_argument("--effect " + a.text + ": a component (.fx, .fz, .fy) is only given for sensor_offset");
  const char* end = value.data() + value.size();
  const auto [ptr, ec] = std::from_chars(value.data(), end, a.value);
  if (value.empty() || ec != std::errc() || ptr != end || !std::isfinite(a.value))
    throw std::invalid_argument("--effect " + a.text + ": '" + std::string(value) + "' is not a number");
  if (a.value < effect->min || a.value > effect->max) {
    std::ostringstream out;
    out << "--effect " << a.text << ": " << effect->name << " must lie in [" << effect->min << ", " << effect->max
        << "]" << (effect->unit.empty() ? "" : " " + effect->unit);
    throw std::invalid_argument(out.str());
  }
  return a;
}

std::string scene_override(const EffectInfo& effect, double value, double scene_value) {
  if (effect.kind != EffectKind::physical) throw std::invalid_argument(effect.name + " is not a scene parameter");
  return effect.scene_key + "=" + effect.scene_value(effect.relative ? value * scene_value : value);
}

double scene_key_value(const EffectInfo& effect, std::span<const std::pair<std::string, double>> scene_values) {
  for (const auto& [name, value] : scene_values)
    if (name == effect.name) return value;
  return effect.baseline;
}

double model_value(const EffectInfo& effect, std::span<const std::pair<std::string, double>> scene_values) {
  return effect.relative ? 1.0 : scene_key_value(effect, scene_values);
}

std::vector<double> probe_values_for(const EffectInfo& effect, double model_value) {
  std::vector<double> probes;
  for (double p : effect.probe_values) {
    const double v = std::clamp(effect.relative ? p : p + (model_value - effect.baseline),
                                std::max(effect.min, effect.probe_floor), effect.max);
    // a probe clamped onto the model's value or onto another probe would repeat a run
    if (v != model_value && std::find(probes.begin(), probes.end(), v) == probes.end()) probes.push_back(v);
  }
  return probes;
}

}  // namespace analysis
