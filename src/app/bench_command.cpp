// bucketdem bench: times the engine on a settled dense bed of N mixed polyhedra, or
// on a scene's dig (dig_bench.h).
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/commands.h"
#include "app/dig_bench.h"
#include "app/frame_of_state.h"
#include "app/options.h"
#include "app/output_paths.h"
#include "app/test_bed.h"
#include "dem/contact_stage.h"
#include "dem/state_hash.h"
#include "dem/step.h"
#include "scene/run_driver.h"
#include "render/renderer.h"

namespace app {
namespace {

constexpr const char* kHelp = R"(usage: bucketdem bench [--workload bed] [--particles N] [--threads T] [--steps S] [--json]
                       [--seed K] [--cache DIR] [--assets DIR] [--dt S] [--png FILE] [--verbose]
       bucketdem bench --workload dig --scene SCENE [--seconds T] [--threads N] [--json]
                       [--cache DIR] [--set key=value ...]

--workload bed (the default) builds (or loads from the cache) a settled bed of N
polyhedra of the paper's sizes (GSD 10-20 mm, D50 14 mm, the six prototypes in equal
numbers) in a box, then times S steps of it and prints particle-steps per second,
contact pairs per step, the split of time between the stages and the memory per particle.

--workload dig times T simulated seconds of a scene's dig on the path `bucketdem run`
takes (the scene's trajectory or operator model, the load-cell recorder and snapshots;
no rendering), from the scene's cached pile, made first if the cache lacks it (not
timed). It prints particle-steps per second, wall seconds per simulated second, the
contacts per particle, the list rebuilds, the time per stage and the State's hash; with
--json one JSON object on the last line (docs/benchmarks.md).

  --workload W    bed or dig (default bed)
  --scene SCENE   dig: the scene file
  --seconds T     dig: simulated seconds of dig timed (default 2)
  --set key=value dig: a scene override, as for bucketdem run (repeatable)
  --particles N   bed: number of particles (default 17000)
  --threads T     OpenMP threads (default: all cores)
  --steps S       timed steps (default 200)
  --json          print one JSON object instead of text
  --seed K        seed of the bed (default 1)
  --cache DIR     where settled beds and piles are kept (default output/cache)
  --assets DIR    bed: folder holding prototypes.yaml (default: the data folder's assets/: bucketdem --version)
  --dt S          time step of the timed steps (default: the bed's, 75 % of the critical step)
  --png FILE      render the bed after the timed steps (1280 x 720, three-quarter view)
  --verbose       with --png: print the GL backend, renderer and version used
)";

// the dig workload's options, the repeated --set taken out before the strict parser
int dig_bench_command(const Args& all) {
  DigBenchOptions d;
  Args rest;
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i] != "--set") {
      rest.push_back(all[i]);
    } else if (i + 1 < all.size()) {
      d.overrides.push_back(all[++i]);
    } else {
      return std::fprintf(stderr, "bucketdem bench: --set needs key=value\n"), kExitUsage;
    }
  }
  Options o(rest, kHelp);
  if (o.help()) return kExitOk;
  o.text("--workload", "dig");
  d.scene = o.text("--scene", "");
  const std::string seconds = o.text("--seconds", "2");
  d.threads = static_cast<int>(o.integer("--threads", omp_get_num_procs(), 1, 1024));
  d.json = o.flag("--json");
  d.cache_dir = o.text("--cache", "output/cache");
  if (!o.finish()) return kExitUsage;
  if (d.scene.empty()) return std::fprintf(stderr, "bucketdem bench: --workload dig needs --scene\n"), kExitUsage;
  require_folder_path("--cache", d.cache_dir);
  char* end = nullptr;
  d.seconds = std::strtod(seconds.c_str(), &end);
  if (end == seconds.c_str() || *end != '\0' || !(d.seconds > 0.0) || !std::isfinite(d.seconds))
    return std::fprintf(stderr, "bucketdem bench: --seconds expects a positive number, got '%s'\n", seconds.c_str()),
           kExitUsage;
  dig_bench(d);
  return kExitOk;
}

// the workload named by --workload (bed when absent)
std::string workload_of(const Args& args) {
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--workload") return args[i + 1];
  return "bed";
}

}  // namespace

int bench_command(const Args& args) {
  const std::string workload = workload_of(args);
  if (workload == "dig") return dig_bench_command(args);
  if (workload != "bed")
    return std::fprintf(stderr, "bucketdem bench: --workload must be bed or dig, got '%s'\n", workload.c_str()),
           kExitUsage;
  Options o(args, kHelp);
  if (o.help()) return kExitOk;
  o.text("--workload", "bed");
  const int particles = o.integer("--particles", 17000, 10, 10'000'000);
  const int threads = o.integer("--threads", omp_get_num_procs(), 1, 1024);
  const int steps = o.integer("--steps", 200, 1, 100'000'000);
  const bool json = o.flag("--json");
  const int seed = o.integer("--seed", 1, 0, 1 << 30);
  const std::filesystem::path cache = o.text("--cache", "output/cache");
  const std::filesystem::path assets = o.text("--assets", default_asset_dir());
  const std::string dt_text = o.text("--dt", "");
  const std::string png = o.text("--png", "");
  const bool verbose = o.flag("--verbose");
  if (!o.finish()) return kExitUsage;
  // checked before the bed is made, which takes minutes for a large one
  double dt_s = 0.0;
  if (!dt_text.empty()) {
    char* end = nullptr;
    dt_s = std::strtod(dt_text.c_str(), &end);
    if (end == dt_text.c_str() || *end != '\0' || !(dt_s > 0.0) || !std::isfinite(dt_s))
      return std::fprintf(stderr, "bucketdem bench: --dt expects a positive number of seconds, got '%s'\n",
                          dt_text.c_str()),
             kExitUsage;
  }
  require_folder_path("--cache", cache);
  if (!png.empty()) require_writable_file_path("--png", png);

  omp_set_num_threads(threads);
  TestBed bed = make_settled_bed(assets, particles, static_cast<std::uint64_t>(seed), cache, !json);
  dem::State& s = bed.state;
  if (dt_s > 0.0) bed.model.dt_s = dt_s;
  s.work.neighbour_s = s.work.detection_s = s.work.force_s = s.work.integration_s = 0.0;
  const std::int64_t builds0 = s.neighbours.builds;
  double contacts = 0.0, steady = 0.0;
  // only the steps are timed: the counting below is the bench's own (serial) bookkeeping
  double seconds = 0.0;
  std::chrono::steady_clock::time_point step_start;
  const auto time_step = [&](dem::State&) { step_start = std::chrono::steady_clock::now(); };
  const auto timed_and_checked = [&](dem::State& state) {
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
    dem::check_health(bed.model, state);  // untimed: no figure from a bed that blew up (a --dt too large)
  };
  scene::RunDriver driver({{"timed", &bed.model, scene::until_step(s.step + steps), time_step, timed_and_checked}});
  driver.add_hook([&](const dem::State& state) {
    const dem::SteadyFaceCount c = dem::count_steady_faces(state);
    contacts += static_cast<double>(c.touching);
    steady += static_cast<double>(c.steady);
  });
  try {
    dem::check_health(bed.model, s);
    driver.run(s);
  } catch (const dem::SimulationError& e) {
    std::fprintf(stderr, "bucketdem bench: the simulation blew up: %s\n", e.what());
    return kExitSimulation;
  }
  const double rate = static_cast<double>(particles) * steps / seconds;
  const MemoryUse mem = memory_use(s);
  const dem::Workspace& w = s.work;
  if (json) {
    std::printf(
        "{\"particles\": %d, \"threads\": %d, \"steps\": %d, \"seconds\": %.6f, \"particle_steps_per_s\": %.1f, "
        "\"contacts_per_step\": %.1f, \"candidate_pairs\": %zu, \"neighbour_rebuilds\": %lld, \"dt_s\": %.4g, "
        "\"time_split_s\": {\"neighbours\": %.4f, \"detection\": %.4f, \"forces\": %.4f, \"integration\": %.4f}, "
        "\"steady_face_share\": %.3f, "
        "\"state_bytes_per_particle\": %.0f, \"workspace_bytes_per_particle\": %.0f, \"state_hash\": \"%016llx\"}\n",
        particles, threads, steps, seconds, rate, contacts / steps, s.neighbours.particle_pairs.size(),
        static_cast<long long>(s.neighbours.builds - builds0), bed.model.dt_s, w.neighbour_s, w.detection_s, w.force_s,
        w.integration_s, contacts > 0 ? steady / contacts : 0.0, mem.state_bytes / particles,
        mem.workspace_bytes / particles, static_cast<unsigned long long>(dem::state_hash(s)));
  } else {
    std::printf("bench: %d particles, %d thread(s), %d steps of dt = %.4g s in %.3f s\n", particles, threads, steps,
                bed.model.dt_s, seconds);
    std::printf("  %.0f particle-steps/s, %.1f contacts per step (%zu candidate pairs, %lld list rebuilds)\n", rate,
                contacts / steps, s.neighbours.particle_pairs.size(),
                static_cast<long long>(s.neighbours.builds - builds0));
    std::printf("  %.0f%% of the touching pairs hold a steady face (their face search is skipped)\n",
                contacts > 0 ? 100 * steady / contacts : 0.0);
    const double total = w.neighbour_s + w.detection_s + w.force_s + w.integration_s;
    std::printf("  time: neighbours %.0f%%, contact detection %.0f%%, forces %.0f%%, integration %.0f%%\n",
                100 * w.neighbour_s / total, 100 * w.detection_s / total, 100 * w.force_s / total,
                100 * w.integration_s / total);
    std::printf("  memory: %.0f B/particle of State (saved), %.0f B/particle of workspace\n",
                mem.state_bytes / particles, mem.workspace_bytes / particles);
  }
  if (!png.empty()) {
    render::RenderSettings settings;
    settings.camera = render::CameraPreset::three_quarter;
    const auto r0 = std::chrono::steady_clock::now();
    render::render_png(frame_of_state(bed.model, s), settings, png);
    const double render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
    if (!json) std::printf("  rendered %s in %.2f s (including GL start-up)\n", png.c_str(), render_s);
    if (verbose) std::printf("%s\n", render::describe_gl(render::shared_renderer()).c_str());
  }
  return kExitOk;
}

}  // namespace app
