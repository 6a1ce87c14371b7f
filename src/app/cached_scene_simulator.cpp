#include "app/cached_scene_simulator.h"

#include "analysis/simulation_run.h"
#include "app/run_scene.h"
#include "dem/state_hash.h"
#include "scene/pile_scene.h"

namespace app {

analysis::Simulator cached_scene_simulator(const std::filesystem::path& scene, std::vector<std::string> base_overrides,
                                           const std::filesystem::path& runs_dir,
                                           const std::filesystem::path& cache_dir, int threads, bool progress,
                                           std::vector<std::filesystem::path> known_runs) {
  return [=](const std::vector<std::string>& overrides) {
    RunOptions r;
    r.scene = scene;
    r.overrides = base_overrides;
    r.overrides.insert(r.overrides.end(), overrides.begin(), overrides.end());
    r.cache_dir = cache_dir;
    r.threads = threads;
    r.progress = progress;
    std::string joined;
    for (const std::string& o : r.overrides) joined += o + "\n";
    for (const std::filesystem::path& known : known_runs) {  // a baseline replicate is a probe pile's reference
      RunOptions k = r;
      k.out_dir = known;
      if (run_complete_for(k)) return analysis::load_run(known).record;
    }
    r.out_dir = runs_dir / ("run-" + scene::hex_key(dem::text_hash(scene.string() + "\n" + joined)));
    if (!run_complete_for(r)) run_scene(r);  // a finished run of this very request is reused
    return analysis::load_run(r.out_dir).record;
  };
}

}  // namespace app
