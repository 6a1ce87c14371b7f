// bucketdem calibrate-repose: the paper's trial and error on the friction angle,
// automated (app/repose_calibration.h). Every trial is a pile of the pile cache, so a
// repeated calibration costs nothing and a series run reuses the pile found.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "app/commands.h"
#include "app/executor_options.h"
#include "app/executor_runs.h"
#include "app/exit_codes.h"
#include "app/run_tasks.h"
#include "app/options.h"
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

constexpr const char* kHelp = R"(usage: bucketdem calibrate-repose SCENE [--target-deg A] [--tolerance-deg T]
                                  [--key KEY] [--max-trials N] [--step-deg S]
                                  [--set key=value ...] [--cache DIR] [--json FILE] [--threads N]
                                  [--executor local|slurm] [--retry] [--partition P] [--time-limit T]
                                  [--sbatch-arg ARG ...] [--poll-s S]

Makes the scene's pile (pile protocol, docs/scene-format.md) with different friction
angles until its slope lies within the tolerance of the target, as the paper did by
hand (31 deg reached with phi = 35 deg). Prints every trial and the angle found.

  --target-deg A     slope to reach (default 31)
  --tolerance-deg T  accepted miss (default 1)
  --key KEY          the friction that is varied (default contact.particle_particle.friction_deg;
                     e.g. contact.particle_plate.friction_deg)
  --max-trials N     piles to make at most (default 8)
  --step-deg S       first step from the scene's value (default 5)
  --set key=value    scene overrides (repeatable), applied before the trials' friction
  --cache DIR        pile cache (default output/cache): trials already made are reused
  --json FILE        write the trials and the result as JSON
  --threads N        OpenMP threads (default: all cores; slurm: 1)
  --executor local   the piles made in this process (default)
  --executor slurm   each trial's pile a Slurm task (`bucketdem run --pile-only`; the cache
                     on a filesystem the nodes share, the tasks' logs in CACHE/tasks/logs).
                     The trials depend on each other: one runs at a time
  --retry            a failed task once more
  --partition P, --time-limit T, --sbatch-arg ARG, --poll-s S   as for campaign

Exit codes: 0 converged, 1 not converged (the closest trial is reported), 2 bad
command line, 3 bad scene, 4 a pile blew up.
)";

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

}  // namespace

int calibrate_repose_command(const Args& all) {
  static const std::set<std::string> kValued = {"--target-deg", "--tolerance-deg", "--key",       "--max-trials",
                                                "--step-deg",   "--cache",         "--json",      "--threads",
                                                "--executor",   "--partition",     "--time-limit", "--poll-s",
                                                "--jobs"};
  ExecutorOptions run_on;
  Args args = all;
  run_on.sbatch_extra = take_sbatch_args(args);
  Args rest;
  std::string scene_file;
  std::vector<std::string> overrides;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--set" && i + 1 < args.size()) {
      overrides.push_back(args[++i]);
    } else if (kValued.contains(args[i]) && i + 1 < args.size()) {
      rest.push_back(args[i]);
      rest.push_back(args[++i]);
    } else if (!args[i].starts_with("-") && scene_file.empty()) {
      scene_file = args[i];
    } else {
      rest.push_back(args[i]);
    }
  }
  Options o(rest, kHelp);
  if (o.help()) return kExitOk;
  ReposeSearch search;
  const std::string target = o.text("--target-deg", "31"), tolerance = o.text("--tolerance-deg", "1"),
                    step = o.text("--step-deg", "5");
  const std::string key = o.text("--key", "contact.particle_particle.friction_deg");
  search.max_trials = static_cast<int>(o.integer("--max-trials", 8, 1, 100));
  const std::filesystem::path cache = o.text("--cache", "output/cache");
  const std::string json_file = o.text("--json", "");
  const int threads = static_cast<int>(o.integer("--threads", 0, 0, 1024));
  const bool executor_ok = read_executor_options(o, run_on);
  if (!o.finish() || !executor_ok) return kExitUsage;
  if (run_on.jobs != 1)
    return std::fprintf(stderr, "bucketdem calibrate-repose: --jobs: the trials depend on each other, one at a time\n"),
           kExitUsage;
  if (scene_file.empty()) return std::fprintf(stderr, "bucketdem calibrate-repose: no SCENE (see --help)\n"), kExitUsage;
  try {
    search.target_deg = std::stod(target);
    search.tolerance_deg = std::stod(tolerance);
    search.step_deg = std::stod(step);
  } catch (const std::exception&) {
    return std::fprintf(stderr, "bucketdem calibrate-repose: --target-deg, --tolerance-deg and --step-deg take numbers\n"),
           kExitUsage;
  }
  if (!(search.target_deg > 0 && search.target_deg < 90))
    return std::fprintf(stderr, "bucketdem calibrate-repose: --target-deg must lie in (0, 90), got %s\n", target.c_str()),
           kExitUsage;
  if (!(search.tolerance_deg > 0 && std::isfinite(search.tolerance_deg)) || !(search.step_deg > 0 && std::isfinite(search.step_deg)))
    return std::fprintf(stderr, "bucketdem calibrate-repose: --tolerance-deg and --step-deg must be positive, got %s and %s\n",
                        tolerance.c_str(), step.c_str()),
           kExitUsage;
  if (threads > 0) omp_set_num_threads(threads);
  return with_exit_codes("calibrate-repose", [&] {
    const auto pile_scene = [&](double phi_deg) {
      std::vector<std::string> sets = overrides;
      if (!std::isnan(phi_deg)) sets.push_back(key + "=" + scene::format_number(phi_deg));
      const scene::Config cfg = scene::Config::load(scene_file, sets);
      scene::PileScene ps = scene::read_pile_scene(cfg, default_asset_dir() / "prototypes.yaml");
      return std::pair{cfg, ps};
    };
    // the scene's own value is the start (and the scene must be valid before any work)
    const auto [cfg0, ps0] = pile_scene(std::nan(""));
    search.start_deg = cfg0.get<double>(key, 35.0);
    // every section read and checked, the searched key among them (a misspelt key is unknown)
    std::vector<std::string> with_key = overrides;
    with_key.push_back(key + "=" + scene::format_number(search.start_deg));
    (void)read_run_settings(scene::Config::load(scene_file, with_key));
    const int task_threads = threads_per_run(run_on, threads);
    const std::unique_ptr<RunExecutor> executor =
        run_on.spawns_runs() ? make_executor(run_on, task_threads, cache / "tasks" / "slurm") : nullptr;
    ProgressLine progress(true);
    const ReposeCalibration c = calibrate_repose(search, [&](double phi_deg) {
      const auto [cfg, ps] = pile_scene(phi_deg);
      if (executor) make_pile_as_task(*executor, trial_request(scene_file, overrides, key, phi_deg, cache), task_threads,
                                      run_on.retry);
      const Pile pile = obtain_pile(ps, {cache, 60.0, false}, progress);
      progress.note("trial: " + key + " = " + scene::format_number(phi_deg) + " deg -> slope " +
                    std::to_string(pile.figures.slope.angle_deg) + " deg (" + std::to_string(pile.figures.particles) +
                    " particles)");
      return pile.figures.slope.angle_deg;
    });
    std::printf("calibrate-repose: %s\n  trial  %-12s slope_deg\n", c.message.c_str(), "phi_deg");
    for (size_t k = 0; k < c.trials.size(); ++k)
      std::printf("  %5zu  %-12.4g %.2f\n", k + 1, c.trials[k].friction_deg, c.trials[k].slope_deg);
    std::printf("  %s: %s = %.4g deg gives a slope of %.2f deg (target %.2f +- %.2f)\n",
                c.converged ? "found" : "closest", key.c_str(), c.friction_deg, c.slope_deg, search.target_deg,
                search.tolerance_deg);
    if (!json_file.empty()) {
      auto trials = scene::Json::array();
      for (const ReposeTrial& t : c.trials)
        trials.push_back(scene::Json{{"friction_deg", t.friction_deg}, {"slope_deg", t.slope_deg}});
      scene::write_file_atomically(json_file, scene::json_text(scene::Json{{"scene", scene_file},
                                                                           {"key", key},
                                                                           {"target_deg", search.target_deg},
                                                                           {"tolerance_deg", search.tolerance_deg},
                                                                           {"converged", c.converged},
                                                                           {"friction_deg", c.friction_deg},
                                                                           {"slope_deg", c.slope_deg},
                                                                           {"message", c.message},
                                                                           {"trials", trials}}) +
                                                  "\n");
    }
    return c.converged ? kExitOk : kExitFailure;
  });
}

}  // namespace app
