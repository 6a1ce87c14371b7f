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
#include "app/diagnosis_setup.h"
#include "app/commands.h"
#include "app/executor_options.h"
#include "app/cli.h"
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
  const std::vector<std::string> candidates = split_candidates(c.candidates);
  const std::filesystem::path out_dir = out_dir_or_default(c.out, "diagnose", c.measured.front());
  DiagnosisSetup setup{c.measured, c.runs, c.scene,
                       c.runs_dir.empty() ? out_dir / "runs" : std::filesystem::path(c.runs_dir), c.cache, c.threads,
                       c.probe_piles, c.confirm_piles, candidates, c.run_on};
  const std::unique_ptr<PreparedDiagnosis> prepared = prepare_diagnosis(setup);
  analysis::DiagnosisOptions options;
  options.max_effects = static_cast<std::size_t>(c.max_effects);
  options.max_probe_extensions = static_cast<std::size_t>(c.probe_extensions);
  options.weighted = !c.unweighted;
  options.confirm_on_new_piles = c.confirm_piles > 0;
  options.detection_limits = c.detection_limits;
  const analysis::Diagnosis d = analysis::diagnose(prepared->input, options);
  write_diagnosis(c, {joined(c.measured), c.runs, &prepared->aligned, &d}, out_dir);
  return kExitOk;
}

}  // namespace app
