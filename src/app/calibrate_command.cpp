// bucketdem calibrate: fits physical catalogue parameters to one or several
// measured records together by re-simulating the scene(s) (docs/analysis.md).
#include "app/calibrate_command.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "analysis/calibration.h"
#include "analysis/calibration_report.h"
#include "analysis/measured_data.h"
#include "analysis/validation_error.h"
#include "app/analysis_command_support.h"
#include "app/cached_scene_simulator.h"
#include "app/executor_options.h"
#include "app/exit_codes.h"
#include "app/options.h"
#include "app/scene_effect_values.h"
#include "dem/step.h"
#include "scene/atomic_file.h"
#include "scene/input_error.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kHelp = R"(usage: bucketdem calibrate --measured M.csv [--measured M2.csv ...] --scene S [--scene S2 ...]
                           --param NAME[=LO:HI[:START]] [--param ...] [--max-runs N]
                           [--set key=value ...] [--out DIR] [--json FILE] [--threads N] [--cache DIR]
                           [--executor local|slurm] [--jobs N] [--retry] [--partition P]
                           [--time-limit T] [--sbatch-arg ARG ...] [--poll-s S]

Fits physical parameters of the effect catalogue (docs/analysis.md) to the measured
records together, by re-simulating the scene at trial values chosen by NLopt's
derivative-free bounded optimiser BOBYQA. The objective is the sum over records of
the mean squared fx, fz residual on each record's aligned grid (every record counts
the same). The uncertainty comes from the curvature at the fit: one finite-difference
run per parameter (and scene), kept out of the search budget; the residual variance is
inflated for the time-correlation of DEM residuals (effective sample count).

  --measured M.csv   a measured record (M.meta.yaml beside it); repeat for several
  --scene S          the scene that simulates the records: one for all (the records are
                     repeats of one dig and share its runs) or one per --measured, in order
  --param SPEC       a parameter to fit: NAME (bounds: the catalogue range, start: the
                     first scene's own value), NAME=LO:HI, or NAME=LO:HI:START. Names:
                     interface_friction, rolling_resistance, particle_size (a factor on
                     each scene's own size), density, bin_width
  --max-runs N       simulation runs in all, search and uncertainty (default 12; each run
                     of a real scene takes minutes; one found complete on disk takes none,
                     but counts)
  --set key=value    an override for every run, e.g. --set seed=3 (repeatable)
  --out DIR          calibration.json, report.md, calibrated.yaml and runs/run-HASH/
                     (default output/calibrate/<name of the first M>)
  --json FILE        also write the calibration JSON to FILE ("-": stdout)
  --threads N        OpenMP threads per run (default: all cores; with --jobs N: the cores / N;
                     slurm: 1)
  --cache DIR        where piles are cached (default: output/cache)

Each run is a `bucketdem run` of the scene with the --set overrides plus the trial's,
in DIR/runs/run-HASH/, reused when complete: a run at the same values is never
repeated, within one calibration or across invocations. calibrated.yaml extends the
scene with the fitted values (with several scenes: calibrated-<scene name>.yaml each).

Where the runs are made (the calibration does not depend on it); a trial's runs (one per
scene) and the uncertainty's runs are made at once:
{executor options}
Exit codes: 0 calibration written (a fit at a bound is a result, see its notes), 2 bad
command line (unknown or non-calibratable parameter, bounds outside the catalogue
range), 3 bad input file (measured record, scene), 4 a simulation blew up.
)";

}  // namespace

int calibrate_command(const Args& raw) {
  Args args = raw;
  const std::vector<std::string> measured_paths = take_repeated(args, "--measured");
  const std::vector<std::string> scenes = take_repeated(args, "--scene");
  const std::vector<std::string> param_specs = take_repeated(args, "--param");
  const std::vector<std::string> sets = take_repeated(args, "--set");
  ExecutorOptions run_on;
  run_on.sbatch_extra = take_sbatch_args(args);
  const std::string help = with_executor_help(kHelp);
  Options o(args, help.c_str());
  if (o.help()) return kExitOk;
  const long long max_runs = o.integer("--max-runs", 12, 1, 1000);
  const std::string out_text = o.text("--out", "");
  const std::string json_path = o.text("--json", "");
  const long long threads = o.integer("--threads", 0, 0, 1024);
  const std::string cache_dir = o.text("--cache", "output/cache");
  const bool executor_ok = read_executor_options(o, run_on);
  if (!o.finish() || !executor_ok) return kExitUsage;
  if (measured_paths.empty()) return std::fprintf(stderr, "bucketdem: calibrate needs --measured M.csv\n"), kExitUsage;
  if (scenes.empty()) return std::fprintf(stderr, "bucketdem: calibrate needs --scene S\n"), kExitUsage;
  if (scenes.size() != 1 && scenes.size() != measured_paths.size())
    return std::fprintf(stderr, "bucketdem: calibrate: give one --scene for all records or one per --measured (%zu "
                                "records, %zu scenes)\n",
                        measured_paths.size(), scenes.size()),
           kExitUsage;
  if (param_specs.empty())
    return std::fprintf(stderr, "bucketdem: calibrate needs --param NAME[=LO:HI] (e.g. --param interface_friction)\n"),
           kExitUsage;
  for (const std::string& s : sets)
    if (s.find('=') == std::string::npos)
      return std::fprintf(stderr, "bucketdem: --set %s: expected key=value\n", s.c_str()), kExitUsage;
  analysis::CalibrationProblem problem;
  std::set<std::string> names;
  for (const std::string& spec : param_specs) {
    try {
      problem.parameters.push_back(analysis::parse_calibration_parameter(spec));
    } catch (const std::invalid_argument& e) {
      return std::fprintf(stderr, "bucketdem: %s\n", e.what()), kExitUsage;
    }
    if (!names.insert(problem.parameters.back().name).second)
      return std::fprintf(stderr, "bucketdem: --param %s given twice\n", problem.parameters.back().name.c_str()),
             kExitUsage;
  }
  for (const std::string& m : measured_paths)
    if (!std::filesystem::exists(m))
      return std::fprintf(stderr, "bucketdem: --measured %s: no such file\n", m.c_str()), kExitBadInput;
  for (const std::string& s : scenes)
    if (!std::filesystem::exists(s))
      return std::fprintf(stderr, "bucketdem: --scene %s: no such file\n", s.c_str()), kExitBadInput;
  const std::filesystem::path out_dir =
      out_text.empty() ? std::filesystem::path("output/calibrate") / std::filesystem::path(measured_paths.front()).stem()
                       : std::filesystem::path(out_text);
  return with_exit_codes("calibrate", [&] {
    std::vector<analysis::MeasuredData> measured;
    for (const std::string& m : measured_paths) measured.push_back(analysis::load_measured(m));
    // one simulator per distinct scene: records of one scene share its runs
    std::map<std::string, std::size_t> simulator_of;
    std::vector<std::string> record_scenes, simulator_scenes;
    std::vector<SceneRequests> requests;
    const int run_threads = run_on.spawns_runs() ? threads_per_run(run_on, static_cast<int>(threads)) : static_cast<int>(threads);
    std::shared_ptr<ExecutorRuns> runs;
    if (run_on.spawns_runs())
      runs = std::make_shared<ExecutorRuns>(make_executor(run_on, run_threads, out_dir / "runs" / "slurm"), run_threads,
                                            out_dir / "runs", run_on.retry);
    for (std::size_t k = 0; k < measured.size(); ++k) {
      const std::string& s = scenes.size() == 1 ? scenes.front() : scenes[k];
      record_scenes.push_back(s);
      if (!simulator_of.contains(s)) {
        simulator_of[s] = problem.simulators.size();
        simulator_scenes.push_back(s);
        // the scene's own values: the start, and the base of a relative effect (particle_size)
        problem.scene_values.push_back(scene_effect_values(s, sets));
        requests.push_back({s, sets, out_dir / "runs", cache_dir, run_threads, true, {}});
        problem.simulators.push_back(runs ? executor_scene_simulator(requests.back(), runs)
                                          : cached_scene_simulator(requests.back()));
      }
      problem.records.push_back({measured_paths[k], &measured[k], simulator_of[s]});
    }
    if (runs)
      problem.prepare_runs = [&requests, runs](const std::vector<std::pair<std::size_t, std::vector<std::string>>>& batch) {
        std::vector<RunOptions> todo;
        for (const auto& [simulator, overrides] : batch) todo.push_back(requests[simulator].request(overrides));
        runs->make(todo);
      };
    analysis::CalibrationOptions options;
    options.max_runs = static_cast<int>(max_runs);
    int trial = 0;
    options.on_trial = [&](const analysis::CalibrationTrial& t) {
      std::string values;
      for (std::size_t j = 0; j < t.values.size(); ++j)
        values += (j ? ", " : "") + problem.parameters[j].name + "=" + std::to_string(t.values[j]);
      std::fprintf(stderr, "calibrate: trial %d (%s): %s -> objective %.6g N^2 (%d new run%s)\n", ++trial,
                   t.purpose.c_str(), values.c_str(), t.objective, t.new_runs, t.new_runs == 1 ? "" : "s");
    };
    const analysis::Calibration c = analysis::calibrate(problem, options);

    scene::create_output_folder(out_dir);
    const analysis::CalibrationReportInput report{measured_paths, record_scenes, &c, simulator_scenes};
    scene::write_file_atomically(out_dir / "report.md", analysis::calibration_markdown(report));
    const std::string json = scene::json_text(analysis::calibration_json(report)) + "\n";
    scene::write_file_atomically(out_dir / "calibration.json", json);
    std::vector<std::string> written;
    for (const auto& [s, index] : simulator_of) {
      const std::filesystem::path file =
          out_dir / (simulator_of.size() == 1 ? std::string("calibrated.yaml")
                                              : "calibrated-" + std::filesystem::path(s).stem().string() + ".yaml");
      scene::write_file_atomically(file, analysis::calibrated_scene_text(s, file, c, index, sets));
      written.push_back(file.string());
    }
    if (json_path == "-")
      std::fputs(json.c_str(), stdout);
    else {
      if (!json_path.empty()) scene::write_file_atomically(json_path, json);
      std::printf("calibrate: %s\n  report: %s\n", analysis::calibration_summary(c).c_str(),
                  (out_dir / "report.md").string().c_str());
      for (const std::string& w : written) std::printf("  calibrated scene: %s\n", w.c_str());
    }
    return kExitOk;
  });
}

}  // namespace app
