// bucketdem run: a scene from the pile to the load-cell record (app/run_scene.h).
#include <cstdio>
#include <set>
#include <string>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/options.h"
#include "app/output_claim.h"
#include "app/output_paths.h"
#include "app/run_scene.h"
#include "dem/step.h"
#include "analysis/validation_error.h"
#include "scene/atomic_file.h"
#include "scene/input_error.h"

namespace app {
namespace {

constexpr const char* kHelp = R"(usage: bucketdem run SCENE [--out DIR] [--threads N] [--set key=value ...] [--cache DIR]
                     [--pile-only] [--measured M.csv] [--regenerate-pile] [--quiet] [--allow-long-run] [--force]
       bucketdem run --resume DIR [--threads N] [--measured M.csv]

Runs a scene (docs/scene-format.md): makes the pile by the paper's protocol, or reuses
the cached pile made from the same inputs, then drives the bucket along its trajectory
and records the load cells at 100 Hz. Writes DIR/forces.csv, run.json, pile.json,
snapshots/*.vtp (docs/run-output.md).

  --out DIR          run directory (default: output/<scene file name without .yaml>); one that
                     holds another run is refused (exit 5) unless --force, and so is one on a
                     disk with less free space than the run's outputs take (estimated at start)
  --force            clear a run directory that holds another run (its files are deleted)
  --set key=value    override any scene value, e.g. --set contact.particle_bucket.friction_deg=25
                     (repeatable; applied after the scene and the files it extends)
  --threads N        OpenMP threads (default: all cores); results do not depend on it
  --cache DIR        where piles are cached (default: output/cache)
  --regenerate-pile  make the pile again even if one is cached
  --resume DIR       continue a killed run from its last checkpoint; ends with the same
                     files as an uninterrupted run, videos aside (a complete run is left as it is)
  --quiet            no progress output
  --pile-only        make the pile (or find it in the cache), write DIR/pile.json, stop
  --measured M.csv   a measured record (M.meta.yaml beside it) drawn dashed in the video's
                     live force plot, time 0 at its first contact like the run's
  --allow-long-run   run even if the start-up estimate of its cost (the longest pile protocol
                     and dig over the time step, times the pile box's particles) exceeds
                     1e12 particle-steps (weeks on one core): refused otherwise, exit 3

Progress goes to stderr: a progress bar on a terminal, otherwise one line per stage
and one a minute during a long stage.
Exit codes: 0 done, 1 an unexpected error, 2 bad command line, 3 bad scene, asset,
measured file or checkpoint, 4 the simulation blew up, 5 an output file or folder
cannot be written.
)";

}  // namespace

int run_command(const Args& all) {
  // positional SCENE and repeated --set are taken out before the strict option parser
  static const std::set<std::string> kValued = {"--out", "--threads", "--cache", "--resume", "--measured"};
  Args rest;
  RunOptions r;
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i] == "--set") {
      if (i + 1 >= all.size()) return std::fprintf(stderr, "bucketdem run: --set needs key=value\n"), kExitUsage;
      r.overrides.push_back(all[++i]);
    } else if (kValued.contains(all[i]) && i + 1 < all.size()) {
      rest.push_back(all[i]);
      rest.push_back(all[++i]);
    } else if (!all[i].starts_with("-") && r.scene.empty()) {
      r.scene = all[i];
    } else {
      rest.push_back(all[i]);
    }
  }
  Options o(rest, kHelp);
  if (o.help()) return kExitOk;
  r.out_dir = o.text("--out", "");
  const std::string resume = o.text("--resume", "");
  r.threads = static_cast<int>(o.integer("--threads", 0, 0, 1024));
  r.cache_dir = o.text("--cache", "output/cache");
  r.regenerate_pile = o.flag("--regenerate-pile");
  r.progress = !o.flag("--quiet");
  r.pile_only = o.flag("--pile-only");
  r.measured = o.text("--measured", "");
  r.allow_long_run = o.flag("--allow-long-run");
  const bool force = o.flag("--force");
  if (!o.finish()) return kExitUsage;
  if ((o.given("--out") && r.out_dir.empty()) || (o.given("--resume") && resume.empty()) || r.cache_dir.empty())
    return std::fprintf(stderr, "bucketdem run: --out, --resume and --cache need a non-empty path\n"), kExitUsage;
  if (!resume.empty()) {
    if (!r.scene.empty() || !r.overrides.empty())
      return std::fprintf(stderr, "bucketdem run: --resume takes the scene and overrides from the run directory\n"),
             kExitUsage;
    r.resume = true;
    r.out_dir = resume;
  } else if (r.scene.empty()) {
    return std::fprintf(stderr, "bucketdem run: no SCENE given (see --help)\n"), kExitUsage;
  }
  return with_exit_codes("run", [&] {
    if (!r.out_dir.empty()) require_folder_path(r.resume ? "--resume" : "--out", r.out_dir);
    require_folder_path("--cache", r.cache_dir);
    if (!r.resume) {
      if (r.out_dir.empty()) r.out_dir = std::filesystem::path("output") / std::filesystem::path(r.scene).stem();
      claim_run_folder("--out", r.out_dir, force);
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
  });
}

}  // namespace app
