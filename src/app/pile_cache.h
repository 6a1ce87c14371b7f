// The settled pile of a scene: loaded from the cache when one was made from the same
// inputs (scene::PileScene::key), otherwise made by the pile protocol, checkpointed
// while it is made (a killed generation resumes) and stored in the cache. Never
// regenerated silently: the progress line says which and why.
#pragma once

#include <filesystem>
#include <functional>

#include "app/progress_line.h"
#include "dem/state.h"
#include "scene/pile_figures.h"
#include "scene/pile_protocol.h"
#include "scene/pile_scene.h"

namespace app {

struct Pile {
  dem::State state;             // bodies of the pile scene's model; gate inactive
  scene::PileFigures figures;
  scene::PileProgress protocol;  // drops, trimmed, unsettled stages
  std::filesystem::path cache_file;
  bool generated = false;       // made by this call (false: loaded)
  double generation_wall_s = 0.0;
  double particle_steps = 0.0;
};

struct PileRequest {
  std::filesystem::path cache_dir;       // piles go to cache_dir/piles/
  double checkpoint_interval_wall_s = 60.0;
  bool regenerate = false;               // ignore a cached pile
};

// what watches the pile being made (its video); each hook may be empty
struct PileHooks {
  std::function<void(const dem::State&)> after_step;        // after every step
  std::function<void(const dem::State&)> on_resume;         // a generation resumed from this State
  std::function<void(const dem::State&)> after_checkpoint;  // its checkpoint just written
};

Pile obtain_pile(const scene::PileScene& scene, const PileRequest& request, ProgressLine& progress,
                 const PileHooks& hooks = {});

}  // namespace app
