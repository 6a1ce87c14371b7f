// A simulator (analysis::Simulator) that runs a scene with `bucketdem run`
// semantics: the base overrides (e.g. a baseline run's, its seed included) plus
// the candidate's, each override set in its own directory runs_dir/run-HASH/
// (HASH of the scene path and the overrides), reused when complete, so a run is
// never repeated across commands or invocations. Piles come from cache_dir.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/physical_response.h"
#include "app/executor_runs.h"
#include "app/run_scene.h"

namespace app {

// How a scene's simulator turns a candidate's overrides into a run request
struct SceneRequests {
  std::filesystem::path scene;
  std::vector<std::string> base_overrides;
  std::filesystem::path runs_dir, cache_dir = "output/cache";
  int threads = 0;
  bool progress = true;
  // run directories made elsewhere (e.g. the baseline replicates); one that holds a
  // finished run of exactly the request (run_complete_for) is used instead of a new run
  std::vector<std::filesystem::path> known_runs;

  // the request of these overrides, in runs_dir/run-HASH
  RunOptions request(const std::vector<std::string>& overrides) const;
  // a known run that is this request, if any
  std::optional<std::filesystem::path> known_run_for(const RunOptions& request) const;
};

// Runs each request in this process. Each call throws what run_scene throws
// (scene::InputError, dem::SimulationError, scene::OutputError) and what loading the run throws.
analysis::Simulator cached_scene_simulator(const SceneRequests& requests);

analysis::Simulator cached_scene_simulator(const std::filesystem::path& scene, std::vector<std::string> base_overrides,
                                           const std::filesystem::path& runs_dir,
                                           const std::filesystem::path& cache_dir = "output/cache", int threads = 0,
                                           bool progress = true, std::vector<std::filesystem::path> known_runs = {});

// Through `runs` (an executor): the simulator makes a request not made before alone; the
// batch makes its requests at once. The same records as cached_scene_simulator's.
analysis::Simulator executor_scene_simulator(const SceneRequests& requests, std::shared_ptr<ExecutorRuns> runs);
analysis::RunBatch executor_scene_batch(const SceneRequests& requests, std::shared_ptr<ExecutorRuns> runs);

}  // namespace app
