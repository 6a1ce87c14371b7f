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
#include "app/analysis_command_support.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/options.h"
#include "app/run_scene.h"
#include "app/scene_effect_values.h"
#include "dem/step.h"
#include "scene/atomic_file.h"
#include "scene/input_error.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kHelp = R"(usage: bucketdem synthesize --scene S --seed N --out M.csv [--effect NAME=VALUE ...]
                            [--set KEY=VALUE ...] [--truth-run DIR] [--cache DIR] [--threads N]
                            [--noise-N S] [--spikes K] [--spike-amplitude-N A]
       bucketdem synthesize --from RUN_DIR --out M.csv [--effect NAME=VALUE ...] [--seed N] [...]

Makes a measured-format record from a "truth" simulation, as a rig would have
recorded it: the truth's forces and trajectory with the hidden effects, white sensor
noise and spikes, on a clock that starts with the record (at least 1.5 s of the
bucket in the air before contact). Writes M.csv, M.meta.yaml (synthetic: true; the
truth pile's height, slope and bulk unit weight, as a lab would measure them) and
M.truth.json (the hidden effects and seeds).

With --scene the truth is simulated here (`bucketdem run` of S): on its own pile,
made with pile seed N (independent of the model's runs), with every physical effect
given by --effect set in the scene. With --from it is an existing run, which must
have been made with the physical effects named.

  --scene S             the scene of the truth simulation
  --seed N              with --scene: the truth's pile seed, and the seed of the noise and
                        spikes; with --from: the seed of the noise and spikes (default 1)
  --set KEY=VALUE       with --scene: a scene override for the truth (repeatable)
  --truth-run DIR       with --scene: where the truth run goes (default M.truth-run/ beside
                        M.csv); a complete run there made from the same request is reused
  --cache DIR           with --scene: the pile cache (default output/cache)
  --threads N           with --scene: threads of the truth simulation (default: all)
  --from RUN_DIR        the truth run (`bucketdem run` output: forces.csv, run.json)
  --out M.csv           the record to write (its .meta.yaml and .truth.json beside it)
  --effect NAME=VALUE   a catalogue effect (repeatable; docs/analysis.md):
                          instrumental: sensor_offset=N (all components) or sensor_offset.fx=N,
                          sensor_offset.fz=N, sensor_offset.fy=N;  sensor_gain=F;
                          time_lag=S (forces delayed against the trajectory);
                          spikes=K (K spikes);
                          physical: particle_size, interface_friction, rolling_resistance,
                          density, bucket_geometry, bin_width (the catalogue's scene keys;
                          with --from the run must show the override in its run.json).
  --noise-N S           white noise on every force component, N (default 0.5)
  --spikes K            K spikes in addition to any spikes=K effect (default 0)
  --spike-amplitude-N A each spike's size is uniform in [0.5, 1] x A (default 60)

Exit codes: 0 written, 2 bad command line (e.g. an unknown effect or a value out
of its range), 3 bad input run or scene (the message names the file, row and column),
4 the truth simulation blew up.
)";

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

int synthesize_command(const Args& raw) {
  Args args = raw;
  const std::vector<std::string> effect_texts = take_repeated(args, "--effect");
  const std::vector<std::string> sets = take_repeated(args, "--set");
  Options o(args, kHelp);
  if (o.help()) return kExitOk;
  const std::string from = o.text("--from", "");
  const std::string scene = o.text("--scene", "");
  const std::string out = o.text("--out", "");
  const std::string truth_run = o.text("--truth-run", "");
  RunOptions truth_options;
  truth_options.cache_dir = o.text("--cache", truth_options.cache_dir.string());
  truth_options.threads = static_cast<int>(o.integer("--threads", 0, 0, 1024));
  const std::string noise_text = o.text("--noise-N", "0.5");
  const long long spikes = o.integer("--spikes", 0, 0, 100000);
  const std::string amplitude_text = o.text("--spike-amplitude-N", "60");
  const long long seed = o.integer("--seed", 1, 0, (1LL << 62));
  if (!o.finish()) return kExitUsage;
  if (from.empty() == scene.empty() || out.empty())
    return std::fprintf(stderr, "bucketdem: synthesize needs --out M.csv and one of --scene S or --from RUN_DIR\n"),
           kExitUsage;
  if (!from.empty() && (!sets.empty() || !truth_run.empty()))
    return std::fprintf(stderr, "bucketdem: --set and --truth-run belong to --scene (the --from run is made)\n"),
           kExitUsage;
  if (!scene.empty() && !o.given("--seed"))
    return std::fprintf(stderr, "bucketdem: synthesize --scene needs --seed N, the truth's own pile seed\n"), kExitUsage;
  analysis::SynthesisOptions options;
  double noise = 0.0;
  if (!parse_number("--noise-N", noise_text, noise) || !parse_number("--spike-amplitude-N", amplitude_text, options.spike_amplitude_N))
    return kExitUsage;
  if (noise < 0.0 || options.spike_amplitude_N < 0.0)
    return std::fprintf(stderr, "bucketdem: --noise-N and --spike-amplitude-N must be >= 0\n"), kExitUsage;
  options.noise_sigma_N = {noise, noise, noise};
  options.spikes = static_cast<std::size_t>(spikes);
  options.seed = static_cast<std::uint64_t>(seed);
  try {
    for (const std::string& t : effect_texts) options.effects.push_back(analysis::parse_effect_assignment(t));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "bucketdem: %s\n", e.what());
    return kExitUsage;
  }
  return with_exit_codes("synthesize", [&] {
    std::filesystem::path truth_dir = from;
    if (!scene.empty()) {
      truth_options.scene = scene;
      truth_options.overrides = sets;
      std::filesystem::path csv = out;
      truth_options.out_dir = truth_run.empty() ? csv.replace_extension(".truth-run") : std::filesystem::path(truth_run);
      truth_dir = simulate_truth(truth_options, options.effects, seed);
    }
    const analysis::SimulationRun truth = analysis::load_run(truth_dir);
    analysis::SyntheticMeasurement m = analysis::synthesize(truth, options);
    if (!scene.empty())  // the truth run's folder may be temporary: name what made it
      m.metadata.notes = "made by bucketdem synthesize --scene " + scene + " --seed " + std::to_string(seed) +
                         "; the hidden effects are in the .truth.json file beside this record";
    const std::filesystem::path csv = out;
    if (csv.has_parent_path()) scene::create_output_folder(csv.parent_path());
    analysis::write_measured_csv(csv, m.record);
    analysis::write_measured_metadata(analysis::metadata_path_for(csv), m.metadata);
    scene::write_file_atomically(analysis::truth_path_for(csv), scene::json_text(m.truth) + "\n");
    std::printf("synthesize: %s (%zu samples at %g Hz), %s, %s\n", csv.string().c_str(), m.record.size(),
                m.metadata.sampling_rate_Hz, analysis::metadata_path_for(csv).string().c_str(),
                analysis::truth_path_for(csv).string().c_str());
    return kExitOk;
  });
}

}  // namespace app
