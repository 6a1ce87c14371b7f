#include "analysis/synthesis.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/instrumental_effects.h"

namespace analysis {

namespace {

// Prepends samples at the record's step, holding the first pose and force (the
// bucket at rest in the air), until lead_s passes before contact (t = 0).
Record pad_leading_air(const Record& in, double lead_s) {
  const double step_s = median_time_step_s(in);
  Record out;
  const double first = in.time_s.front();
  const auto extra = first > -lead_s ? static_cast<std::size_t>(std::ceil((first + lead_s) / step_s)) : 0;
  for (std::size_t k = extra; k > 0; --k) {
    out.time_s.push_back(first - static_cast<double>(k) * step_s);
    for (Component c : in.components()) out.force(c).push_back(in.force(c).front());
    out.x_m.push_back(in.x_m.front());
    out.z_m.push_back(in.z_m.front());
    out.pitch_deg.push_back(in.pitch_deg.front());
  }
  out.time_s.insert(out.time_s.end(), in.time_s.begin(), in.time_s.end());
  for (Component c : in.components()) out.force(c).insert(out.force(c).end(), in.force(c).begin(), in.force(c).end());
  out.x_m.insert(out.x_m.end(), in.x_m.begin(), in.x_m.end());
  out.z_m.insert(out.z_m.end(), in.z_m.begin(), in.z_m.end());
  out.pitch_deg.insert(out.pitch_deg.end(), in.pitch_deg.begin(), in.pitch_deg.end());
  return out;
}

void require_physical_in_run(const SimulationRun& run, const EffectInfo& effect, const EffectAssignment& a) {
  const std::string wanted = scene_override(effect, a.value);
  const std::optional<std::string> given = override_value(run.metadata, effect.scene_key);
  bool same = false;
  if (given && effect.relative) {
    same = true;  // a factor on the scene's own value, which the run's record does not hold
  } else if (given) {
    try {
      same = std::abs(std::stod(*given) - a.value) <= 1e-9 * std::max(1.0, std::abs(a.value));
    } catch (const std::exception&) {
      same = *given == wanted.substr(effect.scene_key.size() + 1);
    }
  }
  if (!same)
    throw std::invalid_argument("--effect " + a.text + " is physical: the truth run must be made with it, but " +
                                (run.directory / "run.json").string() + " lists " +
                                (given ? effect.scene_key + "=" + *given : "no override of " + effect.scene_key) +
                                "; run `bucketdem run SCENE --set " + wanted + "` and pass that run with --from" +
                                (effect.implemented ? "" : " (note: bucketdem run does not read " + effect.scene_key +
                                                               " yet)"));
}

}  // namespace

std::filesystem::path truth_path_for(const std::filesystem::path& csv_path) {
  std::filesystem::path p = csv_path;
  return p.replace_extension(".truth.json");
}

SyntheticMeasurement synthesize(const SimulationRun& truth, const SynthesisOptions& options) {
  check_consistent(truth.record);
  if (!truth.record.has_trajectory()) throw std::invalid_argument("the truth run has no trajectory");
  if (truth.record.size() < 10) throw std::invalid_argument("the truth run is too short");

  double lag_s = 0.0, gain = 1.0;
  PerComponent offset_N{};
  std::size_t spike_count = options.spikes;
  scene::Json effects = scene::Json::object();
  for (const EffectAssignment& a : options.effects) {
    const EffectInfo& effect = *find_effect(a.name);
    effects[a.component.empty() ? a.name : a.name + "." + a.component] = a.value;
    if (effect.kind == EffectKind::physical) {
      require_physical_in_run(truth, effect, a);
    } else if (effect.id == Effect::time_lag) {
      lag_s = a.value;
    } else if (effect.id == Effect::sensor_gain) {
      gain = a.value;
    } else if (effect.id == Effect::sensor_offset) {
      for (Component c : kAllComponents)
        if (a.component.empty() || a.component == component_column(c)) offset_N[static_cast<std::size_t>(c)] = a.value;
    } else if (effect.id == Effect::spikes) {
      spike_count += static_cast<std::size_t>(std::lround(a.value));
    }
  }

  Record r = pad_leading_air(truth.record, options.lead_s);
  r = instrumental::time_lag(r, lag_s);
  r = instrumental::sensor_gain(r, gain);
  r = instrumental::sensor_offset(r, offset_N);
  {
    // per-component noise, each from its own stream of the seed
    Record noisy = r;
    for (Component c : r.components()) {
      const Record one = instrumental::sensor_noise(r, options.noise_sigma_N[static_cast<std::size_t>(c)],
                                                    options.seed * 4 + static_cast<std::uint64_t>(c));
      noisy.force(c) = one.force(c);
    }
    r = std::move(noisy);
  }
  if (spike_count > 0)
    r = instrumental::spikes(r, {spike_count, options.spike_amplitude_N, 1, options.seed * 4 + 3});
  // the rig's clock starts with the record
  const double t0 = r.time_s.front();
  for (double& t : r.time_s) t -= t0;

  SyntheticMeasurement out;
  out.record = std::move(r);
  MeasuredMetadata& m = out.metadata;
  const PileFigures& pile = truth.metadata.pile;
  if (!pile.height_m) throw std::invalid_argument((truth.directory / "run.json").string() + ": no pile.height_m");
  m.pile_height_m = *pile.height_m;
  m.initial_elevation_m = truth.metadata.initial_elevation_m.value_or(truth.record.z_m.front());
  if (!(m.initial_elevation_m > 0.0)) m.initial_elevation_m = 1e-3;  // the rig's tip never sits on the floor
  m.gravel = "synthetic";
  m.sampling_rate_Hz = std::round(1.0 / median_time_step_s(out.record));
  m.slope_angle_deg = pile.slope_deg;
  m.bulk_unit_weight_kN_m3 = pile.bulk_unit_weight_kN_m3;
  m.synthetic = true;
  std::ostringstream notes;
  notes << "made by bucketdem synthesize from " << truth.directory.string() << " (seed " << options.seed
        << "); the hidden effects are in the .truth.json file beside this record";
  m.notes = notes.str();

  out.truth = scene::Json::object();
  out.truth["source_run"] = truth.directory.string();
  out.truth["source_seed"] = truth.metadata.seed ? scene::Json(*truth.metadata.seed) : scene::Json();
  out.truth["effects"] = effects;
  out.truth["noise_sigma_N"] =
      scene::Json::array({options.noise_sigma_N[0], options.noise_sigma_N[1], options.noise_sigma_N[2]});
  out.truth["spikes"] = static_cast<std::int64_t>(spike_count);
  out.truth["spike_amplitude_N"] = options.spike_amplitude_N;
  out.truth["seed"] = static_cast<std::int64_t>(options.seed);
  out.truth["clock_shift_s"] = -t0;
  return out;
}

}  // namespace analysis
