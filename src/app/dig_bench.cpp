#include "app/dig_bench.h"

#include <unistd.h>

#include <cstdio>

#include "app/run_scene.h"
#include "scene/json_file.h"
#include "scene/pile_scene.h"

namespace app {
namespace {

// a scratch run folder of this process, removed when the bench ends
struct ScratchDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("bucketdem-dig-bench-" + std::to_string(::getpid()));
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

RunOptions dig_run_options(const DigBenchOptions& options, const std::filesystem::path& out) {
  RunOptions r;
  r.scene = options.scene;
  r.overrides = options.overrides;
  r.overrides.push_back("render.enabled=false");
  char duration[64];
  std::snprintf(duration, sizeof duration, "dig.duration_s=%.17g", options.seconds);
  r.overrides.push_back(duration);
  r.out_dir = out;
  r.cache_dir = options.cache_dir;
  r.threads = options.threads;
  r.progress = !options.json;
  return r;
}

scene::Json dig_json(const DigBenchOptions& options, const RunResult& r) {
  const EngineFigures& e = r.engine;
  const double n = r.particles > 0 ? r.particles : 1;
  scene::Json time_split = e.time_split_json();
  time_split["other"] = r.dig_wall_s - e.stages_s();
  return scene::Json{{"workload", "dig"},
                     {"scene", options.scene.string()},
                     {"particles", r.particles},
                     {"threads", options.threads},
                     {"simulated_s", r.dig_simulated_s},
                     {"wall_s", r.dig_wall_s},
                     {"dt_s", r.dt_s},
                     {"particle_steps", r.dig_particle_steps},
                     {"particle_steps_per_s", r.particle_steps_per_s},
                     {"wall_s_per_simulated_s", r.dig_simulated_s > 0 ? r.dig_wall_s / r.dig_simulated_s : 0.0},
                     {"contacts_per_particle", e.particle_contacts_per_step / n},
                     {"plate_contacts_per_particle", e.plate_contacts_per_step / n},
                     {"neighbour_rebuilds", e.neighbour_rebuilds},
                     {"steady_face_share", e.steady_face_share},
                     {"time_split_s", time_split},
                     {"state_hash", scene::hex_key(r.state_hash)}};
}

void print_text(const DigBenchOptions& options, const RunResult& r) {
  const EngineFigures& e = r.engine;
  std::printf("bench dig: %s, %d particles, %d thread(s), %.3f s simulated in %.2f s wall\n",
              options.scene.string().c_str(), r.particles, options.threads, r.dig_simulated_s, r.dig_wall_s);
  std::printf("  %.0f particle-steps/s, %.1f s wall per simulated second\n", r.particle_steps_per_s,
              r.dig_simulated_s > 0 ? r.dig_wall_s / r.dig_simulated_s : 0.0);
  std::printf("  %.2f particle and %.2f plate contacts per particle, %lld list rebuilds\n",
              e.particle_contacts_per_step / r.particles, e.plate_contacts_per_step / r.particles,
              static_cast<long long>(e.neighbour_rebuilds));
  std::printf("  time (s): neighbours %.2f, detection %.2f, forces %.2f, integration %.2f, other %.2f\n",
              e.neighbours_s, e.detection_s, e.forces_s, e.integration_s, r.dig_wall_s - e.stages_s());
}

}  // namespace

void dig_bench(const DigBenchOptions& options) {
  const ScratchDir scratch;
  RunOptions pile = dig_run_options(options, scratch.path);
  pile.pile_only = true;  // made (or found) first, outside the timing
  run_scene(pile);
  const RunResult r = run_scene(dig_run_options(options, scratch.path));
  if (options.json)
    std::printf("%s\n", scene::json_text(dig_json(options, r), 0).c_str());
  else
    print_text(options, r);
}

}  // namespace app
