// A simulator (analysis::Simulator) that runs a scene with `bucketdem run`
// semantics: the base overrides (e.g. a baseline run's, its seed included) plus
// the candidate's, each override set in its own directory runs_dir/run-HASH/
// (HASH of the scene path and the overrides), reused when complete, so a run is
// never repeated across commands or invocations. Piles come from cache_dir.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/physical_response.h"

namespace app {

// Each call throws what run_scene throws (scene::InputError, dem::SimulationError,
// scene::OutputError) and what loading the run throws.
// known_runs: run directories made elsewhere (e.g. the baseline replicates); one that holds
// a finished run of exactly the request (run_complete_for) is used instead of a new run.
analysis::Simulator cached_scene_simulator(const std::filesystem::path& scene, std::vector<std::string> base_overrides,
                                           const std::filesystem::path& runs_dir,
                                           const std::filesystem::path& cache_dir = "output/cache", int threads = 0,
                                           bool progress = true, std::vector<std::filesystem::path> known_runs = {});

}  // namespace app
