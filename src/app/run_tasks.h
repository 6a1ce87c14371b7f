// Runs as executor tasks (app/run_executor.h): the `bucketdem run` command line of a
// request, the piles a set of requests needs made first, and a batch of requests run
// piles first, then the runs, the failed ones once more if asked. Shared by `campaign`
// and the commands that spend re-simulations (diagnose, calibrate).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/run_executor.h"
#include "app/run_scene.h"

namespace app {

// `run` arguments for request r on `threads` threads: a run stopped part-way (its
// checkpoint kept) is resumed; a folder holding anything else is cleared (--force). Not
// --quiet: a task's log (not a terminal) gets a line per stage and one a minute of progress
Args run_arguments(const RunOptions& r, int threads, bool pile_only);

// the pile cache's key of request r's pile (scene::PileScene::key, in hex)
std::string pile_key(const RunOptions& r);

// the log of the pile task of the pile `key`
std::filesystem::path pile_log(const std::filesystem::path& logs_dir, const std::string& key);

// one --pile-only task per distinct pile of `requests` not yet in r.cache_dir; each writes
// its pile.json in piles_dir/KEY and its log in logs_dir
std::vector<RunTask> pile_tasks(const std::vector<RunOptions>& requests, const std::filesystem::path& piles_dir,
                                const std::filesystem::path& logs_dir, int threads);

// the tasks' outcomes, with one more try of the failed ones if `retry`
std::vector<TaskOutcome> run_tasks(RunExecutor& executor, const std::vector<RunTask>& tasks, bool retry);

// A run's task named after its folder, its log logs_dir/FOLDER.log
RunTask dig_task(const RunOptions& r, const std::filesystem::path& logs_dir, int threads);

}  // namespace app
