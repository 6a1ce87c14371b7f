#include "app/cached_scene_simulator.h"

#include "analysis/simulation_run.h"
#include "dem/state_hash.h"
#include "scene/pile_scene.h"

namespace app {

RunOptions SceneRequests::request(const std::vector<std::string>& overrides) const {
  RunOptions r;
  r.scene = scene;
  r.overrides = base_overrides;
  r.overrides.insert(r.overrides.end(), overrides.begin(), overrides.end());
  r.cache_dir = cache_dir;
  r.threads = threads;
  r.progress = progress;
  std::string joined;
  for (const std::string& o : r.overrides) joined += o + "\n";
  r.out_dir = runs_dir / ("run-" + scene::hex_key(dem::text_hash(scene.string() + "\n" + joined)));
  return r;
}

std::optional<std::filesystem::path> SceneRequests::known_run_for(const RunOptions& request) const {
  for (const std::filesystem::path& known : known_runs) {  // a baseline replicate is a probe pile's reference
    RunOptions k = request;
    k.out_dir = known;
    if (run_complete_for(k)) return known;
  }
  return std::nullopt;
}

analysis::Simulator cached_scene_simulator(const SceneRequests& requests) {
  return [requests](const std::vector<std::string>& overrides) {
    const RunOptions r = requests.request(overrides);
    if (const auto known = requests.known_run_for(r)) return analysis::load_run(*known).record;
    if (!run_complete_for(r)) run_scene(r);  // a finished run of this very request is reused
    return analysis::load_run(r.out_dir).record;
  };
}

analysis::Simulator cached_scene_simulator(const std::filesystem::path& scene, std::vector<std::string> base_overrides,
                                           const std::filesystem::path& runs_dir,
                                           const std::filesystem::path& cache_dir, int threads, bool progress,
                                           std::vector<std::filesystem::path> known_runs) {
  return cached_scene_simulator(
      SceneRequests{scene, std::move(base_overrides), runs_dir, cache_dir, threads, progress, std::move(known_runs)});
}

analysis::Simulator executor_scene_simulator(const SceneRequests& requests, std::shared_ptr<ExecutorRuns> runs) {
  return [requests, runs](const std::vector<std::string>& overrides) {
    const RunOptions r = requests.request(overrides);
    if (const auto known = requests.known_run_for(r)) return analysis::load_run(*known).record;
    return runs->record(r);
  };
}

analysis::RunBatch executor_scene_batch(const SceneRequests& requests, std::shared_ptr<ExecutorRuns> runs) {
  return [requests, runs](const std::vector<std::vector<std::string>>& batch) {
    std::vector<RunOptions> todo;
    for (const std::vector<std::string>& overrides : batch) {
      RunOptions r = requests.request(overrides);
      if (!requests.known_run_for(r)) todo.push_back(std::move(r));
    }
    runs->make(todo);
  };
}

}  // namespace app
