// `bucketdem run`: a scene from start to finish — the pile (cached or made), the
// bucket on its trajectory, the load-cell record, snapshots, checkpoints, run.json
// (docs/run-output.md). A run killed at any moment resumes from its last checkpoint
// and ends with the same files as an uninterrupted one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/engine_stats.h"
#include "scene/config.h"

namespace app {

struct RunOptions {
  std::filesystem::path scene;          // ignored when resuming (the run directory knows it)
  std::vector<std::string> overrides;   // "key.path=value"
  std::filesystem::path out_dir;        // empty: output/<scene file stem>
  std::filesystem::path cache_dir = "output/cache";
  int threads = 0;                      // 0: OpenMP's default
  bool resume = false;                  // continue the run in out_dir
  bool progress = true;                 // progress line on stderr
  bool regenerate_pile = false;
  bool pile_only = false;               // stop once the pile is made (or found) and pile.json written
  std::filesystem::path measured;       // a measured record drawn in the live force plot (optional)
  bool allow_long_run = false;          // run even beyond kMaxParticleSteps (app/run_cost.h)
};

struct RunResult {
  std::filesystem::path out_dir;
  double wall_time_s = 0.0;
  double particle_steps_per_s = 0.0;  // of the dig
  // the dig (all zero for --pile-only)
  int particles = 0;
  double dig_simulated_s = 0.0;
  double dig_wall_s = 0.0;             // the dig's stepping loop, resumed parts included
  double dig_particle_steps = 0.0;     // particles stepped, summed over the dig's steps
  double dt_s = 0.0;
  EngineFigures engine;                // this process's part of the dig
  std::uint64_t state_hash = 0;        // of the State at the end
};

// Throws scene::InputError (bad scene), dem::SimulationError (blow-up),
// scene::OutputError (cannot write).
RunResult run_scene(const RunOptions& options);

// Whether options.out_dir holds a finished run of exactly this request (the same
// scene file and overrides, the scene as it is now, a pile of this engine's recipe):
// such a run need not be made again.
bool run_complete_for(const RunOptions& options);

// Whether the run directory options.out_dir (a --resume) holds a finished run of the
// request it records. Throws scene::InputError if it is no run directory.
bool resumed_run_is_complete(const RunOptions& options);

// The hash of the resolved scene (overrides applied) that run.json records as scene_hash.
std::uint64_t scene_hash(const scene::Config& cfg);

}  // namespace app
