// bucketdem bench: times the engine on a settled dense bed of N mixed polyhedra, or
// on a scene's dig (dig_bench.h).
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

#include "app/commands.h"
#include "app/dig_bench.h"
#include "app/frame_of_state.h"
#include "app/cli.h"
#include "app/output_paths.h"
#include "app/test_bed.h"
#include "dem/contact_stage.h"
#include "dem/state_hash.h"
#include "dem/step.h"
#include "scene/run_driver.h"
#include "render/renderer.h"
#include "scene/json_file.h"
#include "scene/pile_scene.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(--workload bed (the default) builds (or loads from the cache) a settled bed of N
polyhedra of the paper's sizes (GSD 10-20 mm, D50 14 mm, the six prototypes in equal
numbers) in a box, then times S steps of it and prints particle-steps per second,
contact pairs per step, the split of time between the stages and the memory per particle.

--workload dig times T simulated seconds of a scene's dig on the path `bucketdem run`
takes (the scene's trajectory or operator model, the load-cell recorder and snapshots;
no rendering), from the scene's cached pile, made first if the cache lacks it (not
timed). It prints particle-steps per second, wall seconds per simulated second, the
contacts per particle, the list rebuilds, the time per stage and the State's hash; with
--json one JSON object on the last line (docs/benchmarks.md).
)";

struct BenchCommandLine {
  std::string workload = "bed";
  DigBenchOptions dig;
  std::string scene, cache = "output/cache", assets = default_asset_dir().string(), png;
  int particles = 17000, threads = omp_get_num_procs(), steps = 200, seed = 1;
  double seconds = 2.0, dt_s = 0.0;  // dt 0: the bed's own
  bool json = false, verbose = false;
};

// the options of each workload; the other workload's are refused
const char* const kBedOnly[] = {"--particles", "--steps", "--seed", "--assets", "--dt", "--png", "--verbose"};
const char* const kDigOnly[] = {"--scene", "--seconds", "--set"};

void add_options(CLI::App& app, BenchCommandLine& c) {
  app.add_option("--workload", c.workload, "what is timed")->type_name("W")->check(CLI::IsMember({"bed", "dig"}));
  add_text(app, "--scene", c.scene, "SCENE", "dig: the scene file");
  add_number(app, "--seconds", c.seconds, positive_number(), "T", "dig: simulated seconds of dig timed");
  add_repeatable(app, "--set", c.dig.overrides, "KEY=VALUE", "dig: a scene override, as for bucketdem run");
  add_integer(app, "--particles", c.particles, 10, 10'000'000, "bed: number of particles");
  add_integer(app, "--threads", c.threads, 1, 1024, "OpenMP threads")->default_str("all cores");
  add_integer(app, "--steps", c.steps, 1, 100'000'000, "bed: timed steps");
  add_flag(app, "--json", c.json, "print one JSON object instead of text");
  add_integer(app, "--seed", c.seed, 0, 1 << 30, "bed: seed of the bed");
  add_text(app, "--cache", c.cache, "DIR", "where settled beds and piles are kept");
  add_text(app, "--assets", c.assets, "DIR", "bed: folder holding prototypes.yaml (the data folder's assets/: "
                                              "bucketdem --version)");
  add_number(app, "--dt", c.dt_s, positive_number(), "S", "bed: time step of the timed steps")
      ->default_str("the bed's, 75 % of the critical step");
  add_text(app, "--png", c.png, "FILE", "bed: render the bed after the timed steps (1280 x 720, three-quarter view)");
  add_flag(app, "--verbose", c.verbose, "with --png: print the GL backend, renderer and version used");
}

// a bed workload option with --workload dig, or the other way round
void refuse_other_workload(const CLI::App& app, const BenchCommandLine& c) {
  const bool dig = c.workload == "dig";
  for (const char* name : dig ? std::span<const char* const>(kBedOnly) : std::span<const char* const>(kDigOnly))
    if (app.count(name) > 0) throw usage_error(std::string(name) + " belongs to --workload " + (dig ? "bed" : "dig"));
  if (dig && c.scene.empty()) throw usage_error("--workload dig needs --scene");
}

int dig_bench_command(BenchCommandLine& c) {
  DigBenchOptions& d = c.dig;
  d.scene = c.scene;
  d.seconds = c.seconds;
  d.threads = c.threads;
  d.json = c.json;
  d.cache_dir = c.cache;
  require_folder_path("--cache", d.cache_dir);
  dig_bench(d);
  return kExitOk;
}

// the figures of the timed steps
struct BedTiming {
  double seconds = 0.0, contacts = 0.0, steady = 0.0;
  std::int64_t rebuilds = 0;
};

// times the steps only: the counting is the bench's own (serial) bookkeeping
BedTiming time_steps(TestBed& bed, int steps) {
  dem::State& s = bed.state;
  s.work.neighbour_s = s.work.detection_s = s.work.force_s = s.work.integration_s = 0.0;
  const std::int64_t builds0 = s.neighbours.builds;
  BedTiming t;
  std::chrono::steady_clock::time_point step_start;
  const auto start_clock = [&](dem::State&) { step_start = std::chrono::steady_clock::now(); };
  const auto timed_and_checked = [&](dem::State& state) {
    t.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
    dem::check_health(bed.model, state);  // untimed: no figure from a bed that blew up (a --dt too large)
  };
  scene::RunDriver driver({{"timed", &bed.model, scene::until_step(s.step + steps), start_clock, timed_and_checked}});
  driver.add_hook([&](const dem::State& state) {
    const dem::SteadyFaceCount c = dem::count_steady_faces(state);
    t.contacts += static_cast<double>(c.touching);
    t.steady += static_cast<double>(c.steady);
  });
  dem::check_health(bed.model, s);
  driver.run(s);
  t.rebuilds = s.neighbours.builds - builds0;
  return t;
}

void print_bed_figures(const BenchCommandLine& c, const TestBed& bed, const BedTiming& t) {
  const dem::State& s = bed.state;
  const int particles = c.particles, threads = c.threads, steps = c.steps;
  const double rate = static_cast<double>(particles) * steps / t.seconds;
  const MemoryUse mem = memory_use(s);
  const dem::Workspace& w = s.work;
  if (c.json) {
    const scene::Json time_split{{"neighbours", w.neighbour_s},
                                 {"detection", w.detection_s},
                                 {"forces", w.force_s},
                                 {"integration", w.integration_s}};
    const scene::Json result{{"particles", particles},
                             {"threads", threads},
                             {"steps", steps},
                             {"seconds", t.seconds},
                             {"particle_steps_per_s", rate},
                             {"contacts_per_step", t.contacts / steps},
                             {"candidate_pairs", s.neighbours.particle_pairs.size()},
                             {"neighbour_rebuilds", t.rebuilds},
                             {"dt_s", bed.model.dt_s},
                             {"time_split_s", time_split},
                             {"steady_face_share", t.contacts > 0 ? t.steady / t.contacts : 0.0},
                             {"state_bytes_per_particle", mem.state_bytes / particles},
                             {"workspace_bytes_per_particle", mem.workspace_bytes / particles},
                             {"state_hash", scene::hex_key(dem::state_hash(s))}};
    std::printf("%s\n", scene::json_text(result, 0).c_str());
    return;
  }
  std::printf("bench: %d particles, %d thread(s), %d steps of dt = %.4g s in %.3f s\n", particles, threads, steps,
              bed.model.dt_s, t.seconds);
  std::printf("  %.0f particle-steps/s, %.1f contacts per step (%zu candidate pairs, %lld list rebuilds)\n", rate,
              t.contacts / steps, s.neighbours.particle_pairs.size(), static_cast<long long>(t.rebuilds));
  std::printf("  %.0f%% of the touching pairs hold a steady face (their face search is skipped)\n",
              t.contacts > 0 ? 100 * t.steady / t.contacts : 0.0);
  const double total = w.neighbour_s + w.detection_s + w.force_s + w.integration_s;
  std::printf("  time: neighbours %.0f%%, contact detection %.0f%%, forces %.0f%%, integration %.0f%%\n",
              100 * w.neighbour_s / total, 100 * w.detection_s / total, 100 * w.force_s / total,
              100 * w.integration_s / total);
  std::printf("  memory: %.0f B/particle of State (saved), %.0f B/particle of workspace\n",
              mem.state_bytes / particles, mem.workspace_bytes / particles);
}

void render_bed(const BenchCommandLine& c, const TestBed& bed) {
  render::RenderSettings settings;
  settings.camera = render::CameraPreset::three_quarter;
  const auto r0 = std::chrono::steady_clock::now();
  render::render_png(frame_of_state(bed.model, bed.state), settings, c.png);
  const double render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
  if (!c.json) std::printf("  rendered %s in %.2f s (including GL start-up)\n", c.png.c_str(), render_s);
  if (c.verbose) std::printf("%s\n", render::describe_gl(render::shared_renderer()).c_str());
}

}  // namespace

int bench_command(const Args& args) {
  BenchCommandLine c;
  CLI::App app(kDescription, "bucketdem bench");
  set_up_command(app, "Exit codes: 0 done, 2 bad command line, 3 bad scene or asset, 4 the bed or dig blew up,\n"
                      "5 --png or --cache cannot be written.\n");
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  refuse_other_workload(app, c);
  if (c.workload == "dig") return dig_bench_command(c);
  // checked before the bed is made, which takes minutes for a large one
  require_folder_path("--cache", c.cache);
  if (!c.png.empty()) require_writable_file_path("--png", c.png);
  omp_set_num_threads(c.threads);
  TestBed bed = make_settled_bed(c.assets, c.particles, static_cast<std::uint64_t>(c.seed), c.cache, !c.json);
  if (c.dt_s > 0.0) bed.model.dt_s = c.dt_s;
  BedTiming timing;
  try {
    timing = time_steps(bed, c.steps);
  } catch (const dem::SimulationError& e) {
    std::fprintf(stderr, "bucketdem bench: the simulation blew up: %s\n", e.what());
    return kExitSimulation;
  }
  print_bed_figures(c, bed, timing);
  if (!c.png.empty()) render_bed(c, bed);
  return kExitOk;
}

}  // namespace app
