// Runs made through an executor (app/run_executor.h) for a command that spends them
// (diagnose, calibrate): a batch of requests made at once, piles first, the ones already
// finished skipped; a request's record loaded from its folder, made alone if no batch
// made it. A task that failed is remembered: asking for its record throws, naming its log.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analysis/record.h"
#include "app/run_executor.h"
#include "app/run_scene.h"

namespace app {

// Thrown when Ctrl-C stopped the runs: not a std::exception, so that a command's own
// handling of a failed simulation lets it through (the command ends; its runs are kept)
struct RunsInterrupted {};

class ExecutorRuns {
 public:
  // work_dir: the tasks' logs (work_dir/logs) and the piles' pile.json (work_dir/piles)
  ExecutorRuns(std::unique_ptr<RunExecutor> executor, int threads, std::filesystem::path work_dir, bool retry);

  // makes every request whose folder holds no finished run of it; throws RunsInterrupted
  void make(const std::vector<RunOptions>& requests);
  // the record of request r, made first if need be; throws std::runtime_error if its
  // task failed
  analysis::Record record(const RunOptions& r);

 private:
  std::unique_ptr<RunExecutor> executor_;
  int threads_;
  std::filesystem::path work_dir_;
  bool retry_;
  std::map<std::filesystem::path, std::string> failed_;  // run folder -> what became of its task
};

}  // namespace app
