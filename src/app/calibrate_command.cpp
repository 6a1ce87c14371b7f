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
#include "app/cached_scene_simulator.h"
#include "app/executor_options.h"
#include "app/cli.h"
#include "app/scene_effect_values.h"
#include "dem/step.h"
#include "scene/json_file.h"
#include "scene/atomic_file.h"
#include "scene/input_error.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Fits physical parameters of the effect catalogue (docs/analysis.md) to the measured
records together, by re-simulating the scene at trial values chosen by NLopt's
derivative-free bounded optimiser BOBYQA. The objective is the sum over records of
the mean squared fx, fz residual on each record's aligned grid (every record counts
the same). The uncertainty comes from the curvature at the fit: one finite-difference
run per parameter (and scene), kept out of the search budget; the residual variance is
inflated for the time-correlation of DEM residuals (effective sample count).

Each run is a `bucketdem run` of the scene with the --set overrides plus the trial's,
in DIR/runs/run-HASH/, reused when complete: a run at the same values is never
repeated, within one calibration or across invocations. calibrated.yaml extends the
scene with the fitted values (with several scenes: calibrated-<scene name>.yaml each).
Where the runs are made does not change the calibration; a trial's runs (one per scene)
and the uncertainty's runs are made at once.
)";

constexpr const char* kFooter = R"(Exit codes: 0 calibration written (a fit at a bound is a result, see its notes), 2 bad
command line (unknown or non-calibratable parameter, bounds outside the catalogue
range), 3 bad input file (measured record, scene), 4 a simulation blew up.
)";

struct CalibrateCommandLine {
  std::vector<std::string> measured, scenes, params, sets;
  std::string out, json, cache = "output/cache";
  int max_runs = 12, threads = 0;
  ExecutorOptions run_on;
};

void add_options(CLI::App& app, CalibrateCommandLine& c) {
  add_repeatable(app, "--measured", c.measured, "M.csv", "a measured record (M.meta.yaml beside it); repeat for several")
      ->required();
  add_repeatable(app, "--scene", c.scenes, "S",
                 "the scene that simulates the records: one for all (the records are repeats of one dig and share "
                 "its runs) or one per --measured, in order")
      ->required();
  add_repeatable(app, "--param", c.params, "SPEC",
                 "a parameter to fit: NAME (bounds: the catalogue range, start: the first scene's own value), "
                 "NAME=LO:HI, or NAME=LO:HI:START. Names: interface_friction, rolling_resistance, particle_size (a "
                 "factor on each scene's own size), density, bin_width")
      ->required();
  add_integer(app, "--max-runs", c.max_runs, 1, 1000,
              "simulation runs in all, search and uncertainty (each run of a real scene takes minutes; one found "
              "complete on disk takes none, but counts)");
  add_repeatable(app, "--set", c.sets, "KEY=VALUE", "an override for every run, e.g. --set seed=3");
  add_text(app, "--out", c.out, "DIR",
           "calibration.json, report.md, calibrated.yaml and runs/run-HASH/ (default output/calibrate/<name of the "
           "first M>)");
  add_text(app, "--json", c.json, "FILE", "also write the calibration JSON to FILE (\"-\": stdout)");
  add_integer(app, "--threads", c.threads, 0, 1024,
              "OpenMP threads per run (0: all cores; with --jobs N: the cores / N; slurm: 1)");
  add_text(app, "--cache", c.cache, "DIR", "where piles are cached");
  add_executor_options(app, c.run_on);
}

// the command line's parameters, each once; the files, each there
analysis::CalibrationProblem checked_problem(const CalibrateCommandLine& c) {
  if (c.scenes.size() != 1 && c.scenes.size() != c.measured.size())
    throw usage_error("calibrate: give one --scene for all records or one per --measured (" +
                      std::to_string(c.measured.size()) + " records, " + std::to_string(c.scenes.size()) + " scenes)");
  for (const std::string& s : c.sets)
    if (s.find('=') == std::string::npos) throw usage_error("--set " + s + ": expected key=value");
  analysis::CalibrationProblem problem;
  std::set<std::string> names;
  for (const std::string& spec : c.params) {
    try {
      problem.parameters.push_back(analysis::parse_calibration_parameter(spec));
    } catch (const std::invalid_argument& e) {
      throw usage_error(e.what());
    }
    if (!names.insert(problem.parameters.back().name).second)
      throw usage_error("--param " + problem.parameters.back().name + " given twice");
  }
  for (const std::string& m : c.measured)
    if (!std::filesystem::exists(m)) throw scene::InputError("--measured " + m + ": no such file");
  for (const std::string& s : c.scenes)
    if (!std::filesystem::exists(s)) throw scene::InputError("--scene " + s + ": no such file");
  return problem;
}

// The records, and one simulator per distinct scene: records of one scene share its runs.
// Not movable: the problem points into the records and the requests.
struct CalibrationSetup {
  analysis::CalibrationProblem problem;
  std::vector<analysis::MeasuredData> measured;
  std::map<std::string, std::size_t> simulator_of;
  std::vector<std::string> record_scenes, simulator_scenes;
  std::vector<SceneRequests> requests;
};

void set_up(const CalibrateCommandLine& c, const std::filesystem::path& out_dir, CalibrationSetup& s) {
  for (const std::string& m : c.measured) s.measured.push_back(analysis::load_measured(m));
  const ExecutorOptions& run_on = c.run_on;
  const int run_threads = run_on.spawns_runs() ? threads_per_run(run_on, c.threads) : c.threads;
  std::shared_ptr<ExecutorRuns> runs;
  if (run_on.spawns_runs())
    runs = std::make_shared<ExecutorRuns>(make_executor(run_on, run_threads, out_dir / "runs" / "slurm"), run_threads,
                                          out_dir / "runs", run_on.retry);
  analysis::CalibrationProblem& problem = s.problem;
  for (std::size_t k = 0; k < s.measured.size(); ++k) {
    const std::string& scene = c.scenes.size() == 1 ? c.scenes.front() : c.scenes[k];
    s.record_scenes.push_back(scene);
    if (!s.simulator_of.contains(scene)) {
      s.simulator_of[scene] = problem.simulators.size();
      s.simulator_scenes.push_back(scene);
      // the scene's own values: the start, and the base of a relative effect (particle_size)
      problem.scene_values.push_back(scene_effect_values(scene, c.sets));
      s.requests.push_back({scene, c.sets, out_dir / "runs", c.cache, run_threads, true, {}});
      problem.simulators.push_back(runs ? executor_scene_simulator(s.requests.back(), runs)
                                        : cached_scene_simulator(s.requests.back()));
    }
    problem.records.push_back({c.measured[k], &s.measured[k], s.simulator_of[scene]});
  }
  if (runs)
    problem.prepare_runs = [&requests = s.requests,
                            runs](const std::vector<std::pair<std::size_t, std::vector<std::string>>>& batch) {
      std::vector<RunOptions> todo;
      for (const auto& [simulator, overrides] : batch) todo.push_back(requests[simulator].request(overrides));
      runs->make(todo);
    };
}

void write_calibration(const CalibrateCommandLine& c, const CalibrationSetup& s, const analysis::Calibration& fit,
                       const std::filesystem::path& out_dir) {
  scene::create_output_folder(out_dir);
  const analysis::CalibrationReportInput report{c.measured, s.record_scenes, &fit, s.simulator_scenes};
  scene::write_file_atomically(out_dir / "report.md", analysis::calibration_markdown(report));
  const std::string json = scene::json_text(analysis::calibration_json(report)) + "\n";
  scene::write_file_atomically(out_dir / "calibration.json", json);
  std::vector<std::string> written;
  for (const auto& [scene, index] : s.simulator_of) {
    const std::filesystem::path file =
        out_dir / (s.simulator_of.size() == 1 ? std::string("calibrated.yaml")
                                              : "calibrated-" + std::filesystem::path(scene).stem().string() + ".yaml");
    scene::write_file_atomically(file, analysis::calibrated_scene_text(scene, file, fit, index, c.sets));
    written.push_back(file.string());
  }
  if (c.json == "-") {
    std::fputs(json.c_str(), stdout);
    return;
  }
  if (!c.json.empty()) scene::write_file_atomically(c.json, json);
  std::printf("calibrate: %s\n  report: %s\n", analysis::calibration_summary(fit).c_str(),
              (out_dir / "report.md").string().c_str());
  for (const std::string& w : written) std::printf("  calibrated scene: %s\n", w.c_str());
}

}  // namespace

int calibrate_command(const Args& args) {
  CalibrateCommandLine c;
  CLI::App app(kDescription, "bucketdem calibrate");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  CalibrationSetup s;
  s.problem = checked_problem(c);
  const std::filesystem::path out_dir = out_dir_or_default(c.out, "calibrate", c.measured.front());
  set_up(c, out_dir, s);
  analysis::CalibrationOptions options;
  options.max_runs = c.max_runs;
  int trial = 0;
  options.on_trial = [&](const analysis::CalibrationTrial& t) {
    std::string values;
    for (std::size_t j = 0; j < t.values.size(); ++j)
      values += (j ? ", " : "") + s.problem.parameters[j].name + "=" + std::to_string(t.values[j]);
    std::fprintf(stderr, "calibrate: trial %d (%s): %s -> objective %.6g N^2 (%d new run%s)\n", ++trial,
                 t.purpose.c_str(), values.c_str(), t.objective, t.new_runs, t.new_runs == 1 ? "" : "s");
  };
  const analysis::Calibration fit = analysis::calibrate(s.problem, options);
  write_calibration(c, s, fit, out_dir);
  return kExitOk;
}

}  // namespace app
