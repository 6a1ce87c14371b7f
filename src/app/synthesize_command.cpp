// bucketdem synthesize: load-cell style data from a truth simulation with hidden
// effects — a given run (--from) or one made here from a scene with the physical
// effects and its own pile seed (--scene) — writes M.csv, M.meta.yaml (synthetic:
// true) and M.truth.json (the hidden effects, for tests; the analysis never reads it).
#include <cstdio>
#include <filesystem>
#include <string>

#include "analysis/measured_csv.h"
#include "analysis/measured_metadata.h"
#include "analysis/synthesis.h"
#include "app/commands.h"
#include "app/cli.h"
#include "app/run_scene.h"
#include "app/scene_effect_values.h"
#include "dem/step.h"
#include "scene/json_file.h"
#include "scene/atomic_file.h"
#include "scene/input_error.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Makes a measured-format record from a "truth" simulation, as a rig would have
recorded it: the truth's forces and trajectory with the hidden effects, white sensor
noise and spikes, on a clock that starts with the record (at least 1.5 s of the
bucket in the air before contact). Writes M.csv, M.meta.yaml (synthetic: true; the
truth pile's height, slope and bulk unit weight, as a lab would measure them) and
M.truth.json (the hidden effects and seeds).

With --scene S --seed N the truth is simulated here (`bucketdem run` of S): on its own
pile, made with pile seed N (independent of the model's runs), with every physical effect
given by --effect set in the scene. With --from RUN_DIR it is an existing run, which must
have been made with the physical effects named.
)";

constexpr const char* kFooter = R"(Exit codes: 0 written, 2 bad command line (e.g. an unknown effect or a value out
of its range), 3 bad input run or scene (the message names the file, row and column),
4 the truth simulation blew up.
)";

struct SynthesizeCommandLine {
  std::string from, scene, out, truth_run;
  std::vector<std::string> effects, sets;
  RunOptions truth;  // --scene: the truth run's cache and threads
  std::string cache = "output/cache";
  double noise_N = 0.5, spike_amplitude_N = 60.0;
  long long spikes = 0, seed = 1;
};

void add_options(CLI::App& app, SynthesizeCommandLine& c) {
  add_text(app, "--scene", c.scene, "S", "the scene of the truth simulation");
  add_integer(app, "--seed", c.seed, 0, 1LL << 62,
              "with --scene (required there): the truth's pile seed, and the seed of the noise and spikes; with "
              "--from: the seed of the noise and spikes");
  add_repeatable(app, "--set", c.sets, "KEY=VALUE", "with --scene: a scene override for the truth");
  add_text(app, "--truth-run", c.truth_run, "DIR",
           "with --scene: where the truth run goes (default M.truth-run/ beside M.csv); a complete run there made "
           "from the same request is reused");
  add_text(app, "--cache", c.cache, "DIR", "with --scene: the pile cache");
  add_integer(app, "--threads", c.truth.threads, 0, 1024, "with --scene: threads of the truth simulation (0: all)");
  add_text(app, "--from", c.from, "RUN_DIR", "the truth run (`bucketdem run` output: forces.csv, run.json)");
  add_text(app, "--out", c.out, "M.csv", "the record to write (its .meta.yaml and .truth.json beside it)")->required();
  add_repeatable(app, "--effect", c.effects, "NAME=VALUE",
                 "a catalogue effect (docs/analysis.md). Instrumental: sensor_offset=N (all components) or "
                 "sensor_offset.fx=N, sensor_offset.fz=N, sensor_offset.fy=N; sensor_gain=F; time_lag=S (forces "
                 "delayed against the trajectory); spikes=K (K spikes). Physical: particle_size, "
                 "interface_friction, rolling_resistance, density, bucket_geometry, bin_width (the catalogue's "
                 "scene keys; with --from the run must show the override in its run.json)");
  add_number(app, "--noise-N", c.noise_N, non_negative_number(), "S", "white noise on every force component, N");
  add_integer(app, "--spikes", c.spikes, 0, 100000, "K spikes in addition to any spikes=K effect")->type_name("K");
  add_number(app, "--spike-amplitude-N", c.spike_amplitude_N, non_negative_number(), "A",
             "each spike's size is uniform in [0.5, 1] x A");
}

// the combinations of options that make no sense, refused before any work
void check_combination(const CLI::App& app, const SynthesizeCommandLine& c) {
  if (c.from.empty() == c.scene.empty())
    throw usage_error("synthesize needs one of --scene S or --from RUN_DIR");
  if (!c.from.empty() && (!c.sets.empty() || !c.truth_run.empty()))
    throw usage_error("--set and --truth-run belong to --scene (the --from run is made)");
  if (!c.scene.empty() && app.count("--seed") == 0)
    throw usage_error("synthesize --scene needs --seed N, the truth's own pile seed");
}

analysis::SynthesisOptions synthesis_options(const SynthesizeCommandLine& c) {
  analysis::SynthesisOptions options;
  options.noise_sigma_N = {c.noise_N, c.noise_N, c.noise_N};
  options.spike_amplitude_N = c.spike_amplitude_N;
  options.spikes = static_cast<std::size_t>(c.spikes);
  options.seed = static_cast<std::uint64_t>(c.seed);
  try {
    for (const std::string& t : c.effects) options.effects.push_back(analysis::parse_effect_assignment(t));
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  return options;
}

// The truth run of --scene: the scene with the physical effects and its own pile seed,
// in its directory (reused when a complete run there was made from the same request).
std::filesystem::path simulate_truth(const RunOptions& base, const std::vector<analysis::EffectAssignment>& effects,
                                     long long seed) {
  RunOptions r = base;
  const std::vector<std::pair<std::string, double>> scene_values = scene_effect_values(base.scene, base.overrides);
  for (const analysis::EffectAssignment& a : effects) {
    const analysis::EffectInfo* info = analysis::find_effect(a.name);
    if (info && info->kind == analysis::EffectKind::physical)
      r.overrides.push_back(analysis::scene_override(*info, a.value, analysis::scene_key_value(*info, scene_values)));
  }
  r.overrides.push_back("seed=" + std::to_string(seed));
  if (!run_complete_for(r)) run_scene(r);
  return r.out_dir;
}

}  // namespace

int synthesize_command(const Args& args) {
  SynthesizeCommandLine c;
  CLI::App app(kDescription, "bucketdem synthesize");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  check_combination(app, c);
  const analysis::SynthesisOptions options = synthesis_options(c);
  std::filesystem::path truth_dir = c.from;
  if (!c.scene.empty()) {
    RunOptions truth = c.truth;
    truth.scene = c.scene;
    truth.overrides = c.sets;
    truth.cache_dir = c.cache;
    std::filesystem::path csv = c.out;
    truth.out_dir = c.truth_run.empty() ? csv.replace_extension(".truth-run") : std::filesystem::path(c.truth_run);
    truth_dir = simulate_truth(truth, options.effects, c.seed);
  }
  const analysis::SimulationRun truth = analysis::load_run(truth_dir);
  analysis::SyntheticMeasurement m = analysis::synthesize(truth, options);
  if (!c.scene.empty())  // the truth run's folder may be temporary: name what made it
    m.metadata.notes = "made by bucketdem synthesize --scene " + c.scene + " --seed " + std::to_string(c.seed) +
                       "; the hidden effects are in the .truth.json file beside this record";
  const std::filesystem::path csv = c.out;
  if (csv.has_parent_path()) scene::create_output_folder(csv.parent_path());
  analysis::write_measured_csv(csv, m.record);
  analysis::write_measured_metadata(analysis::metadata_path_for(csv), m.metadata);
  scene::write_file_atomically(analysis::truth_path_for(csv), scene::json_text(m.truth) + "\n");
  std::printf("synthesize: %s (%zu samples at %g Hz), %s, %s\n", csv.string().c_str(), m.record.size(),
              m.metadata.sampling_rate_Hz, analysis::metadata_path_for(csv).string().c_str(),
              analysis::truth_path_for(csv).string().c_str());
  return kExitOk;
}

}  // namespace app
