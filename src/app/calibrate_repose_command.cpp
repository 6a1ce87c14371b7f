// bucketdem calibrate-repose: the paper's trial and error on the friction angle,
// automated (app/repose_calibration.h). Every trial is a pile of the pile cache, so a
// repeated calibration costs nothing and a series run reuses the pile found.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "app/commands.h"
#include "app/executor_options.h"
#include "app/executor_runs.h"
#include "app/cli.h"
#include "app/run_tasks.h"
#include "app/run_settings.h"
#include "app/pile_cache.h"
#include "app/repose_calibration.h"
#include "app/test_bed.h"
#include "dem/step.h"
#include "scene/atomic_file.h"
#include "scene/config_range.h"
#include "scene/input_error.h"
#include "scene/json_file.h"
#include "scene/pile_scene.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Makes the scene's pile (pile protocol, docs/scene-format.md) with different friction
angles until its slope lies within the tolerance of the target, as the paper did by
hand (31 deg reached with phi = 35 deg). Prints every trial and the angle found.
With --executor slurm each trial's pile is a Slurm task (`bucketdem run --pile-only`; the
cache on a filesystem the nodes share, the tasks' logs in CACHE/tasks/logs); the trials
depend on each other: one runs at a time.
)";

constexpr const char* kFooter = R"(Exit codes: 0 converged, 1 not converged (the closest trial is reported), 2 bad
command line, 3 bad scene, 4 a pile blew up.
)";

struct ReposeCommandLine {
  std::string scene, key = "contact.particle_particle.friction_deg", json;
  std::vector<std::string> overrides;
  std::filesystem::path cache = "output/cache";
  int threads = 0;
  ReposeSearch search;
  ExecutorOptions run_on;
};

void add_options(CLI::App& app, ReposeCommandLine& c) {
  app.add_option("SCENE", c.scene, "the scene file")->required()->type_name("");
  add_number(app, "--target-deg", c.search.target_deg, number_between(0, 90), "A", "slope to reach");
  add_number(app, "--tolerance-deg", c.search.tolerance_deg, positive_number(), "T", "accepted miss");
  add_text(app, "--key", c.key, "KEY", "the friction that is varied (e.g. contact.particle_plate.friction_deg)");
  add_integer(app, "--max-trials", c.search.max_trials, 1, 100, "piles to make at most");
  add_number(app, "--step-deg", c.search.step_deg, positive_number(), "S", "first step from the scene's value");
  add_repeatable(app, "--set", c.overrides, "KEY=VALUE", "scene overrides, applied before the trials' friction");
  add_path(app, "--cache", c.cache, "DIR", "pile cache: trials already made are reused");
  add_text(app, "--json", c.json, "FILE", "write the trials and the result as JSON");
  add_integer(app, "--threads", c.threads, 0, 1024, "OpenMP threads (0: all cores; slurm: 1)");
  add_executor_options(app, c.run_on);
}

RunOptions trial_request(const std::string& scene_file, std::vector<std::string> overrides, const std::string& key,
                         double phi_deg, const std::filesystem::path& cache) {
  overrides.push_back(key + "=" + scene::format_number(phi_deg));
  RunOptions r;
  r.scene = scene_file;
  r.overrides = overrides;
  r.cache_dir = cache;
  return r;
}

// the trial's pile made by a `run --pile-only` task (then found in the cache); a failed
// task throws, naming its log
void make_pile_as_task(RunExecutor& executor, const RunOptions& r, int threads, bool retry) {
  const std::filesystem::path work = r.cache_dir / "tasks";
  std::filesystem::create_directories(work / "logs");
  for (const TaskOutcome& o : run_tasks(executor, pile_tasks({r}, work / "piles", work / "logs", threads), retry))
    if (!o.succeeded) throw std::runtime_error(o.name + ": " + o.state + ", log " + o.log.string());
  if (interrupted()) throw RunsInterrupted{};
}

// the scene with the friction phi_deg (NaN: the scene's own), read and checked
std::pair<scene::Config, scene::PileScene> pile_scene(const ReposeCommandLine& c, double phi_deg) {
  std::vector<std::string> sets = c.overrides;
  if (!std::isnan(phi_deg)) sets.push_back(c.key + "=" + scene::format_number(phi_deg));
  const scene::Config cfg = scene::Config::load(c.scene, sets);
  scene::PileScene ps = scene::read_pile_scene(cfg, default_asset_dir() / "prototypes.yaml");
  return std::pair{cfg, ps};
}

void print_result(const ReposeCommandLine& c, const ReposeCalibration& r) {
  std::printf("calibrate-repose: %s\n  trial  %-12s slope_deg\n", r.message.c_str(), "phi_deg");
  for (size_t k = 0; k < r.trials.size(); ++k)
    std::printf("  %5zu  %-12.4g %.2f\n", k + 1, r.trials[k].friction_deg, r.trials[k].slope_deg);
  std::printf("  %s: %s = %.4g deg gives a slope of %.2f deg (target %.2f +- %.2f)\n",
              r.converged ? "found" : "closest", c.key.c_str(), r.friction_deg, r.slope_deg, c.search.target_deg,
              c.search.tolerance_deg);
}

void write_json(const ReposeCommandLine& c, const ReposeCalibration& r) {
  auto trials = scene::Json::array();
  for (const ReposeTrial& t : r.trials)
    trials.push_back(scene::Json{{"friction_deg", t.friction_deg}, {"slope_deg", t.slope_deg}});
  scene::write_file_atomically(c.json, scene::json_text(scene::Json{{"scene", c.scene},
                                                                    {"key", c.key},
                                                                    {"target_deg", c.search.target_deg},
                                                                    {"tolerance_deg", c.search.tolerance_deg},
                                                                    {"converged", r.converged},
                                                                    {"friction_deg", r.friction_deg},
                                                                    {"slope_deg", r.slope_deg},
                                                                    {"message", r.message},
                                                                    {"trials", trials}}) +
                                           "\n");
}

}  // namespace

int calibrate_repose_command(const Args& args) {
  ReposeCommandLine c;
  CLI::App app(kDescription, "bucketdem calibrate-repose");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  const ExecutorOptions& run_on = c.run_on;
  if (run_on.jobs != 1) throw usage_error("--jobs: the trials depend on each other, one at a time");
  if (c.threads > 0) omp_set_num_threads(c.threads);
  // the scene's own value is the start (and the scene must be valid before any work)
  const auto [cfg0, ps0] = pile_scene(c, std::nan(""));
  c.search.start_deg = cfg0.get<double>(c.key, 35.0);
  // every section read and checked, the searched key among them (a misspelt key is unknown)
  std::vector<std::string> with_key = c.overrides;
  with_key.push_back(c.key + "=" + scene::format_number(c.search.start_deg));
  (void)read_run_settings(scene::Config::load(c.scene, with_key));
  const int task_threads = threads_per_run(run_on, c.threads);
  const std::unique_ptr<RunExecutor> executor =
      run_on.spawns_runs() ? make_executor(run_on, task_threads, c.cache / "tasks" / "slurm") : nullptr;
  ProgressLine progress(true);
  const ReposeCalibration r = calibrate_repose(c.search, [&](double phi_deg) {
    const auto [cfg, ps] = pile_scene(c, phi_deg);
    if (executor)
      make_pile_as_task(*executor, trial_request(c.scene, c.overrides, c.key, phi_deg, c.cache), task_threads,
                        run_on.retry);
    const Pile pile = obtain_pile(ps, {c.cache, 60.0, false}, progress);
    progress.note("trial: " + c.key + " = " + scene::format_number(phi_deg) + " deg -> slope " +
                  std::to_string(pile.figures.slope.angle_deg) + " deg (" + std::to_string(pile.figures.particles) +
                  " particles)");
    return pile.figures.slope.angle_deg;
  });
  print_result(c, r);
  if (!c.json.empty()) write_json(c, r);
  return r.converged ? kExitOk : kExitFailure;
}

}  // namespace app
