// bucketdem diagnose: names the cause of a disagreement between a measured
// record and the baseline runs, from the effect catalogue (docs/analysis.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>

#include "analysis/aligned_comparison.h"
#include "analysis/diagnosis.h"
#include "analysis/diagnosis_report.h"
#include "analysis/measured_data.h"
#include "analysis/prediction_band.h"
#include "app/analysis_command_support.h"
#include "app/cached_scene_simulator.h"
#include "app/commands.h"
#include "app/executor_options.h"
#include "app/exit_codes.h"
#include "app/scene_effect_values.h"
#include "scene/input_error.h"
#include "dem/step.h"
#include "app/options.h"
#include "render/font.h"
#include "render/png_io.h"
#include "scene/atomic_file.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kHelp = R"(usage: bucketdem diagnose --measured M.csv [M2.csv ...] --runs RUN_DIR [RUN_DIR ...] [--scene S]
                          [--candidates A,B,...] [--max-effects N] [--out DIR] [--json FILE]
                          [--runs-dir DIR] [--cache DIR] [--threads N] [--probe-piles N]
                          [--probe-extensions N] [--unweighted] [--executor local|slurm] [--jobs N]
                          [--retry] [--partition P] [--time-limit T] [--sbatch-arg ARG ...] [--poll-s S]

Names the cause of a disagreement between a measurement and the simulation, from the
catalogue of effects (docs/analysis.md). The baseline runs (replicates with different
pile seeds) give the scatter band; if the measurement lies within it and the noise,
the verdict is "no significant discrepancy". Otherwise each candidate is fitted:
instrumental ones (sensor_offset, sensor_gain, time_lag) directly on the baseline,
physical ones (particle_size, interface_friction, rolling_resistance, density,
bucket_geometry, bin_width) by re-simulating the scene at two probe values each, on
the piles of the first --probe-piles baseline runs (the responses averaged).
Candidates are ranked by BIC on the effective sample count, two effects are found by
forward selection, ties are fitted jointly (one that stays significant there while its
rivals do not is chosen; otherwise, e.g. sensor_gain vs density, the tie is reported
with the measurement that would separate them), and spikes are named when the Hampel
filter removed more samples than noise and the runs' own transients explain, or two or
more larger than any random transient of the runs, at times where none has one.

  --measured M.csv ...  the measured record (M.meta.yaml beside it), or a series of records
                     of the same dig, each on its own pile: they are compared as their mean
                     (records 2.. put on the first one's clock by the bucket's path), whose
                     pile scatter is that of one pile over sqrt(K), so an effect K times
                     smaller in variance stands out (the bulk unit weight: their mean)
  --runs DIR ...     the baseline runs (`bucketdem run` output directories)
  --scene S          the scene the runs were made from: needed for physical candidates
                     (re-simulation) and for the extended scene file
  --candidates LIST  comma-separated catalogue names (default: all)
  --max-effects N    forward selection stops after N effects (default 2)
  --out DIR          report.md, diagnosis.json, diagnosis_fx.png, ..., extended.yaml
                     (default output/diagnose/<name of M>)
  --json FILE        also write the diagnosis JSON to FILE ("-": stdout)
  --runs-dir DIR     where the re-simulations go (default OUT/runs); diagnoses sharing it
                     reuse each other's runs
  --cache DIR        the pile cache of the re-simulations (default output/cache)
  --threads N        threads of each re-simulation (default: all; with --jobs N: the
                     cores / N; slurm: 1)
  --probe-piles N    probe each physical candidate on the piles (seeds) of the first N
                     baseline runs and average the responses (default 3, at most the
                     runs given): on one pile the difference a parameter makes is mostly
                     the chaos it sets off. Costs N references (none for a baseline run
                     made from this very scene and seed: it is used; none for
                     particle_size, whose probes make other grains and are compared with
                     the runs' mean) + 2 N runs per candidate + N confirmations
  --probe-extensions N  a physical fit at the edge of its probes is probed one step further
                     out on every probe pile, at most N times per candidate (default 1; 0:
                     never). Each costs one run per probe pile; finer grains cost much more
                     (particle_size 0.4 on small-dig-through: 2 983 grains, 15 min a run
                     against 12 s; its probes stop at 0.5)
  --unweighted       every sample counts the same in the fits. By
                     default each sample is weighted by 1 / (the runs' scatter there + the
                     noise), so that a quiet phase (the bucket in the air) pins an offset
                     that the dig's chaos hides (docs/analysis.md)

Where the re-simulations are made (the diagnosis does not depend on it: each is a
`bucketdem run` of the same request); a screening's runs are made at once:
{executor options}
Without --scene, physical candidates are listed as skipped (they need re-simulation).
With it, each re-simulation is a `bucketdem run` of the scene with the first baseline
run's overrides, a probe pile's seed and the candidate's, in RUNS_DIR/run-HASH/ (reused
if complete; a baseline run that is exactly the request stands for it).

Exit codes: 0 diagnosis written (see its verdict), 2 bad command line, 3 bad input
file (the message names the file, row and column).
)";

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// the re-simulations: in this process, or through the executor (made at once where the
// diagnosis knows them in advance)
void set_simulator(analysis::DiagnosisInput& input, SceneRequests requests, const ExecutorOptions& run_on) {
  if (!run_on.spawns_runs()) {
    input.simulator = cached_scene_simulator(requests);
    return;
  }
  requests.threads = threads_per_run(run_on, requests.threads);
  auto runs = std::make_shared<ExecutorRuns>(make_executor(run_on, requests.threads, requests.runs_dir / "slurm"),
                                             requests.threads, requests.runs_dir, run_on.retry);
  input.simulator = executor_scene_simulator(requests, runs);
  input.prepare_runs = executor_scene_batch(requests, runs);
}

}  // namespace

int diagnose_command(const Args& raw) {
  Args args = raw;
  const std::vector<std::string> runs = take_list(args, "--runs");
  const std::vector<std::string> measured_paths = take_list(args, "--measured");
  ExecutorOptions run_on;
  run_on.sbatch_extra = take_sbatch_args(args);
  const std::string help = with_executor_help(kHelp);
  Options o(args, help.c_str());
  if (o.help()) return kExitOk;
  const std::string scene = o.text("--scene", "");
  const std::string candidates_text = o.text("--candidates", "");
  const long long max_effects = o.integer("--max-effects", 2, 1, 5);
  const std::string out_text = o.text("--out", "");
  const std::string json_path = o.text("--json", "");
  const std::string runs_dir_text = o.text("--runs-dir", "");
  const std::string cache_dir = o.text("--cache", "output/cache");
  const int threads = static_cast<int>(o.integer("--threads", 0, 0, 1024));
  const long long probe_piles = o.integer("--probe-piles", 3, 1, 100);
  const long long probe_extensions = o.integer("--probe-extensions", 1, 0, 10);
  const bool weighted = !o.flag("--unweighted");
  const bool executor_ok = read_executor_options(o, run_on);
  if (!o.finish() || !executor_ok) return kExitUsage;
  if (measured_paths.empty()) return std::fprintf(stderr, "bucketdem: diagnose needs --measured M.csv\n"), kExitUsage;
  if (runs.empty()) return std::fprintf(stderr, "bucketdem: diagnose needs --runs RUN_DIR [...]\n"), kExitUsage;
  const std::vector<std::string> candidates = split_list(candidates_text);
  for (const std::string& c : candidates)
    if (!analysis::find_effect(c))
      return std::fprintf(stderr, "bucketdem: --candidates: %s\n", analysis::unknown_effect_message(c).c_str()), kExitUsage;
  if (!scene.empty() && !std::filesystem::exists(scene))
    return std::fprintf(stderr, "bucketdem: --scene %s: no such file\n", scene.c_str()), kExitBadInput;
  const std::filesystem::path out_dir =
      out_text.empty() ? std::filesystem::path("output/diagnose") / std::filesystem::path(measured_paths.front()).stem()
                       : std::filesystem::path(out_text);
  return with_exit_codes("diagnose", [&] {
    std::vector<analysis::MeasuredData> series;
    for (const std::string& m : measured_paths) series.push_back(analysis::load_measured(m));
    std::vector<analysis::Record> records;
    std::vector<double> unit_weights;  // the runs' piles
    std::vector<std::string> baseline_overrides;  // the first run's, its seed left out
    std::vector<std::vector<std::string>> pile_seeds;  // "seed=N" of the first probe_piles runs
    auto is_seed = [](const std::string& o) { return o.rfind("seed=", 0) == 0; };
    for (const std::string& r : runs) {
      analysis::SimulationRun run = analysis::load_run(r);
      const auto seed_override = std::find_if(run.metadata.overrides.begin(), run.metadata.overrides.end(), is_seed);
      if (records.empty()) {
        baseline_overrides = run.metadata.overrides;
        std::erase_if(baseline_overrides, is_seed);
      }
      // a run's seed: its override, else the one run.json records; a run without one is skipped as a probe pile
      std::optional<std::string> seed;
      if (seed_override != run.metadata.overrides.end()) seed = *seed_override;
      else if (run.metadata.seed) seed = "seed=" + std::to_string(*run.metadata.seed);
      if (seed && static_cast<long long>(pile_seeds.size()) < probe_piles) pile_seeds.push_back({*seed});
      if (run.metadata.pile.bulk_unit_weight_kN_m3) unit_weights.push_back(*run.metadata.pile.bulk_unit_weight_kN_m3);
      records.push_back(std::move(run.record));
    }
    const analysis::AlignedComparison aligned = analysis::align_for_comparison(series, records);
    analysis::DiagnosisInput input;
    input.aligned = &aligned;
    input.metadata = analysis::series_metadata(series);
    if (!unit_weights.empty()) {
      const analysis::ReplicateSpread spread = analysis::replicate_spread(unit_weights, series.size());
      input.simulated_bulk_unit_weight_kN_m3 = spread.mean;
      input.simulated_bulk_unit_weight_scatter_kN_m3 = spread.next_sigma;
    }
    input.candidates = candidates;
    input.probe_piles = pile_seeds;
    // physical candidates: the scene re-run with the first baseline run's overrides and
    // seed plus the candidate's; each run in its own folder, reused when complete
    if (!scene.empty()) input.scene_values = scene_effect_values(scene, baseline_overrides);
    if (!scene.empty()) {
      const SceneRequests requests{scene, baseline_overrides,
                                   runs_dir_text.empty() ? out_dir / "runs" : std::filesystem::path(runs_dir_text),
                                   cache_dir, threads, true, std::vector<std::filesystem::path>(runs.begin(), runs.end())};
      set_simulator(input, requests, run_on);
    }
    analysis::DiagnosisOptions options;
    options.max_effects = static_cast<std::size_t>(max_effects);
    options.max_probe_extensions = static_cast<std::size_t>(probe_extensions);
    options.weighted = weighted;
    analysis::Diagnosis d = analysis::diagnose(input, options);

    scene::create_output_folder(out_dir);
    analysis::DiagnosisReportInput report{joined(measured_paths), runs, &aligned, &d};
    const std::vector<std::string> plots = analysis::write_diagnosis_plots(report, out_dir);
    scene::write_file_atomically(out_dir / "report.md", analysis::diagnosis_markdown(report, plots));
    const std::string json = scene::json_text(analysis::diagnosis_json(report)) + "\n";
    scene::write_file_atomically(out_dir / "diagnosis.json", json);
    if (!scene.empty() && !d.extended_overrides.empty())
      scene::write_file_atomically(out_dir / "extended.yaml",
                                   analysis::extended_scene_text(scene, out_dir / "extended.yaml", d.extended_overrides));
    if (json_path == "-")
      std::fputs(json.c_str(), stdout);
    else {
      if (!json_path.empty()) scene::write_file_atomically(json_path, json);
      std::printf("diagnose: %s\n  report: %s\n", analysis::diagnosis_summary(d).c_str(),
                  (out_dir / "report.md").string().c_str());
    }
    return kExitOk;
  });
}

}  // namespace app
