// bucketdem diagnose: names the cause of a disagreement between a measured
// record and the baseline runs, from the effect catalogue (docs/analysis.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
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
#include "app/cli.h"
#include "app/scene_effect_values.h"
#include "scene/json_file.h"
#include "scene/input_error.h"
#include "dem/step.h"
#include "render/font.h"
#include "render/png_io.h"
#include "scene/atomic_file.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Names the cause of a disagreement between a measurement and the simulation, from the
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
more larger than any random transient of the runs, at times where none has one. Every
effect the fit chooses is then confirmed on piles the fit never saw (--confirm-piles), or
it is listed as a suspect, not a cause; the report gives each candidate's detection limit.

Without --scene, physical candidates are listed as skipped (they need re-simulation).
With it, each re-simulation is a `bucketdem run` of the scene with the first baseline
run's overrides, a probe pile's seed and the candidate's, in RUNS_DIR/run-HASH/ (reused
if complete; a baseline run that is exactly the request stands for it). Where the
re-simulations are made does not change the diagnosis; a screening's runs are made at once.
)";

constexpr const char* kFooter = R"(Exit codes: 0 diagnosis written (see its verdict), 2 bad command line, 3 bad input
file (the message names the file, row and column).
)";

struct DiagnoseCommandLine {
  std::vector<std::string> measured, runs;
  std::string scene, candidates, out, json, runs_dir, cache = "output/cache";
  int threads = 0;
  long long max_effects = 2, probe_piles = 3, probe_extensions = 1, confirm_piles = 3;
  bool unweighted = false, detection_limits = false;
  ExecutorOptions run_on;
};

void add_options(CLI::App& app, DiagnoseCommandLine& c) {
  add_list(app, "--measured", c.measured, "M.csv",
           "the measured record (M.meta.yaml beside it), or a series of records of the same dig, each on its own "
           "pile: they are compared as their mean (records 2.. put on the first one's clock by the bucket's path), "
           "whose pile scatter is that of one pile over sqrt(K), so an effect K times smaller in variance stands "
           "out (the bulk unit weight: their mean)")
      ->required();
  add_list(app, "--runs", c.runs, "DIR", "the baseline runs (`bucketdem run` output directories)")->required();
  add_text(app, "--scene", c.scene, "S",
           "the scene the runs were made from: needed for physical candidates (re-simulation) and for the "
           "extended scene file");
  add_text(app, "--candidates", c.candidates, "LIST", "comma-separated catalogue names (default: all)");
  add_integer(app, "--max-effects", c.max_effects, 1, 5, "forward selection stops after N effects");
  add_text(app, "--out", c.out, "DIR",
           "report.md, diagnosis.json, diagnosis_fx.png, ..., extended.yaml (default output/diagnose/<name of M>)");
  add_text(app, "--json", c.json, "FILE", "also write the diagnosis JSON to FILE (\"-\": stdout)");
  add_text(app, "--runs-dir", c.runs_dir, "DIR",
           "where the re-simulations go (default OUT/runs); diagnoses sharing it reuse each other's runs");
  add_text(app, "--cache", c.cache, "DIR", "the pile cache of the re-simulations");
  add_integer(app, "--threads", c.threads, 0, 1024,
              "threads of each re-simulation (0: all; with --jobs N: the cores / N; slurm: 1)");
  add_integer(app, "--probe-piles", c.probe_piles, 1, 100,
              "probe each physical candidate on the piles (seeds) of the first N baseline runs and average the "
              "responses (at most the runs given): on one pile the difference a parameter makes is mostly the "
              "chaos it sets off. Costs N references (none for a baseline run made from this very scene and seed: "
              "it is used; none for particle_size, whose probes make other grains and are compared with the runs' "
              "mean) + 2 N runs per candidate + N confirmations");
  add_integer(app, "--probe-extensions", c.probe_extensions, 0, 10,
              "a physical fit at the edge of its probes is probed one step further out on every probe pile, at "
              "most N times per candidate (0: never). Each costs one run per probe pile; finer grains cost much "
              "more (particle_size 0.4 on small-dig-through: 2 983 grains, 15 min a run against 12 s; its probes "
              "stop at 0.5)");
  add_integer(app, "--confirm-piles", c.confirm_piles, 0, 100,
              "confirm every effect the fit chooses on N piles that no baseline run or probe uses (seeds "
              "100001, 100002, ...; 0: no confirmation): with its parameters fixed it must lower the error it was "
              "named for there and make no phase's error worse beyond those piles' scatter, or it is a suspect, "
              "not a cause. Costs N runs + N per model with physical effects. Without --scene each baseline run "
              "left out of the fit in turn is the new pile");
  add_flag(app, "--detection-limits", c.detection_limits,
           "screen every candidate even when the measurement lies within the scatter, for the physical "
           "candidates' detection limits (their probe runs); the instrumental ones' are always given (no run)");
  add_flag(app, "--unweighted", c.unweighted,
           "every sample counts the same in the fits. By default each sample is weighted by 1 / (the runs' "
           "scatter there + the noise), so that a quiet phase (the bucket in the air) pins an offset that the "
           "dig's chaos hides (docs/analysis.md)");
  add_executor_options(app, c.run_on);
}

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

// what the baseline runs give the diagnosis
struct Baseline {
  std::vector<analysis::Record> records;
  std::vector<double> unit_weights;                   // the runs' piles
  std::vector<std::string> overrides;                 // the first run's, its seed left out
  std::vector<std::vector<std::string>> pile_seeds;  // "seed=N" of the first probe_piles runs
  std::set<std::string> seeds;                       // "seed=N" of every run
};

Baseline load_baseline(const std::vector<std::string>& runs, long long probe_piles) {
  Baseline b;
  auto is_seed = [](const std::string& o) { return o.rfind("seed=", 0) == 0; };
  for (const std::string& r : runs) {
    analysis::SimulationRun run = analysis::load_run(r);
    const auto seed_override = std::find_if(run.metadata.overrides.begin(), run.metadata.overrides.end(), is_seed);
    if (b.records.empty()) {
      b.overrides = run.metadata.overrides;
      std::erase_if(b.overrides, is_seed);
    }
    // a run's seed: its override, else the one run.json records; a run without one is skipped as a probe pile
    std::optional<std::string> seed;
    if (seed_override != run.metadata.overrides.end()) seed = *seed_override;
    else if (run.metadata.seed) seed = "seed=" + std::to_string(*run.metadata.seed);
    if (seed && static_cast<long long>(b.pile_seeds.size()) < probe_piles) b.pile_seeds.push_back({*seed});
    if (seed) b.seeds.insert(*seed);
    if (run.metadata.pile.bulk_unit_weight_kN_m3) b.unit_weights.push_back(*run.metadata.pile.bulk_unit_weight_kN_m3);
    b.records.push_back(std::move(run.record));
  }
  return b;
}

void write_diagnosis(const DiagnoseCommandLine& c, const analysis::DiagnosisReportInput& report,
                     const std::filesystem::path& out_dir) {
  const analysis::Diagnosis& d = *report.diagnosis;
  scene::create_output_folder(out_dir);
  const std::vector<std::string> plots = analysis::write_diagnosis_plots(report, out_dir);
  scene::write_file_atomically(out_dir / "report.md", analysis::diagnosis_markdown(report, plots));
  const std::string json = scene::json_text(analysis::diagnosis_json(report)) + "\n";
  scene::write_file_atomically(out_dir / "diagnosis.json", json);
  if (!c.scene.empty() && !d.extended_overrides.empty())
    scene::write_file_atomically(out_dir / "extended.yaml",
                                 analysis::extended_scene_text(c.scene, out_dir / "extended.yaml", d.extended_overrides));
  if (c.json == "-") {
    std::fputs(json.c_str(), stdout);
    return;
  }
  if (!c.json.empty()) scene::write_file_atomically(c.json, json);
  std::printf("diagnose: %s\n  report: %s\n", analysis::diagnosis_summary(d).c_str(),
              (out_dir / "report.md").string().c_str());
}

}  // namespace

int diagnose_command(const Args& args) {
  DiagnoseCommandLine c;
  CLI::App app(kDescription, "bucketdem diagnose");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  const std::vector<std::string> candidates = split_list(c.candidates);
  for (const std::string& name : candidates)
    if (!analysis::find_effect(name)) throw usage_error("--candidates: " + analysis::unknown_effect_message(name));
  if (!c.scene.empty() && !std::filesystem::exists(c.scene))
    throw scene::InputError("--scene " + c.scene + ": no such file");
  const std::filesystem::path out_dir =
      c.out.empty() ? std::filesystem::path("output/diagnose") / std::filesystem::path(c.measured.front()).stem()
                    : std::filesystem::path(c.out);
  std::vector<analysis::MeasuredData> series;
  for (const std::string& m : c.measured) series.push_back(analysis::load_measured(m));
  const Baseline baseline = load_baseline(c.runs, c.probe_piles);
  const analysis::AlignedComparison aligned = analysis::align_for_comparison(series, baseline.records);
  analysis::DiagnosisInput input;
  input.aligned = &aligned;
  input.metadata = analysis::series_metadata(series);
  if (!baseline.unit_weights.empty()) {
    const analysis::ReplicateSpread spread = analysis::replicate_spread(baseline.unit_weights, series.size());
    input.simulated_bulk_unit_weight_kN_m3 = spread.mean;
    input.simulated_bulk_unit_weight_scatter_kN_m3 = spread.next_sigma;
  }
  input.candidates = candidates;
  input.probe_piles = baseline.pile_seeds;
  for (long long seed = 100001; static_cast<long long>(input.confirmation_piles.size()) < c.confirm_piles; ++seed)
    if (!baseline.seeds.contains("seed=" + std::to_string(seed)))
      input.confirmation_piles.push_back({"seed=" + std::to_string(seed)});
  // physical candidates: the scene re-run with the first baseline run's overrides and
  // seed plus the candidate's; each run in its own folder, reused when complete
  if (!c.scene.empty()) {
    input.scene_values = scene_effect_values(c.scene, baseline.overrides);
    const SceneRequests requests{c.scene, baseline.overrides,
                                 c.runs_dir.empty() ? out_dir / "runs" : std::filesystem::path(c.runs_dir), c.cache,
                                 c.threads, true, std::vector<std::filesystem::path>(c.runs.begin(), c.runs.end())};
    set_simulator(input, requests, c.run_on);
  }
  analysis::DiagnosisOptions options;
  options.max_effects = static_cast<std::size_t>(c.max_effects);
  options.max_probe_extensions = static_cast<std::size_t>(c.probe_extensions);
  options.weighted = !c.unweighted;
  options.confirm_on_new_piles = c.confirm_piles > 0;
  options.detection_limits = c.detection_limits;
  const analysis::Diagnosis d = analysis::diagnose(input, options);
  write_diagnosis(c, {joined(c.measured), c.runs, &aligned, &d}, out_dir);
  return kExitOk;
}

}  // namespace app
