// bucketdem run: a scene from the pile to the load-cell record (app/run_scene.h).
#include <cstdio>
#include <string>

#include "app/cli.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/output_claim.h"
#include "app/output_paths.h"
#include "app/run_scene.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Runs a scene (docs/scene-format.md): makes the pile by the paper's protocol, or reuses
the cached pile made from the same inputs, then drives the bucket along its trajectory
and records the load cells at 100 Hz. Writes DIR/forces.csv, run.json, pile.json,
snapshots/*.vtp (docs/run-output.md). `bucketdem run --resume DIR` continues a killed run.
)";

constexpr const char* kFooter = R"(Progress goes to stderr: a progress bar on a terminal, otherwise one line per stage
and one a minute during a long stage.
Exit codes: 0 done, 1 an unexpected error, 2 bad command line, 3 bad scene, asset,
measured file or checkpoint, 4 the simulation blew up, 5 an output file or folder
cannot be written.
)";

struct RunCommandLine {
  std::string scene, out, resume, cache = "output/cache", measured;
  std::vector<std::string> overrides;
  int threads = 0;
  bool force = false, quiet = false, regenerate_pile = false, pile_only = false, allow_long_run = false;
};

void add_options(CLI::App& app, RunCommandLine& c) {
  app.add_option("SCENE", c.scene, "the scene file (not with --resume)")->type_name("");
  add_text(app, "--out", c.out, "DIR",
           "run directory (default: output/<scene file name without .yaml>); one that holds another run is "
           "refused (exit 5) unless --force, and so is one on a disk with less free space than the run's "
           "outputs take (estimated at start)");
  add_flag(app, "--force", c.force, "clear a run directory that holds another run (its files are deleted)");
  add_repeatable(app, "--set", c.overrides, "KEY=VALUE",
                 "override any scene value, e.g. --set contact.particle_bucket.friction_deg=25 (applied after the "
                 "scene and the files it extends)");
  add_integer(app, "--threads", c.threads, 0, 1024, "OpenMP threads (0: all cores); results do not depend on it");
  add_text(app, "--cache", c.cache, "DIR", "where piles are cached");
  add_flag(app, "--regenerate-pile", c.regenerate_pile, "make the pile again even if one is cached");
  add_text(app, "--resume", c.resume, "DIR",
           "continue a killed run from its last checkpoint; ends with the same files as an uninterrupted run, "
           "videos aside (a complete run is left as it is)");
  add_flag(app, "--quiet", c.quiet, "no progress output");
  add_flag(app, "--pile-only", c.pile_only, "make the pile (or find it in the cache), write DIR/pile.json, stop");
  add_text(app, "--measured", c.measured, "M.csv",
           "a measured record (M.meta.yaml beside it) drawn dashed in the video's live force plot, time 0 at its "
           "first contact like the run's");
  add_flag(app, "--allow-long-run", c.allow_long_run,
           "run even if the start-up estimate of its cost (the longest pile protocol and dig over the time step, "
           "times the pile box's particles) exceeds 1e12 particle-steps (weeks on one core): refused otherwise, "
           "exit 3");
}

RunOptions run_options(const RunCommandLine& c) {
  RunOptions r;
  r.scene = c.scene;
  r.overrides = c.overrides;
  r.out_dir = c.resume.empty() ? c.out : c.resume;
  r.cache_dir = c.cache;
  r.threads = c.threads;
  r.resume = !c.resume.empty();
  r.progress = !c.quiet;
  r.regenerate_pile = c.regenerate_pile;
  r.pile_only = c.pile_only;
  r.measured = c.measured;
  r.allow_long_run = c.allow_long_run;
  return r;
}

}  // namespace

int run_command(const Args& args) {
  RunCommandLine c;
  CLI::App app(kDescription, "bucketdem run");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  if (!c.resume.empty() && (!c.scene.empty() || !c.overrides.empty()))
    throw usage_error("--resume takes the scene and overrides from the run directory");
  if (c.resume.empty() && c.scene.empty()) throw usage_error("no SCENE given (see --help)");
  RunOptions r = run_options(c);
  if (!r.out_dir.empty()) require_folder_path(r.resume ? "--resume" : "--out", r.out_dir);
  require_folder_path("--cache", r.cache_dir);
  if (!r.resume) {
    if (r.out_dir.empty()) r.out_dir = std::filesystem::path("output") / std::filesystem::path(r.scene).stem();
    claim_run_folder("--out", r.out_dir, c.force);
  }
  if (r.resume && resumed_run_is_complete(r)) {
    std::printf("run: %s is complete (run.json); nothing to resume\n", r.out_dir.string().c_str());
    return kExitOk;
  }
  const RunResult result = run_scene(r);
  if (r.pile_only)
    std::printf("run: %s: the pile in %.1f s wall (pile.json)\n", result.out_dir.string().c_str(), result.wall_time_s);
  else
    std::printf("run: %s in %.1f s wall, %.0f particle-steps/s in the dig\n", result.out_dir.string().c_str(),
                result.wall_time_s, result.particle_steps_per_s);
  return kExitOk;
}

}  // namespace app
