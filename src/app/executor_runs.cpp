#include "app/executor_runs.h"

#include <cstdio>
#include <set>
#include <stdexcept>

#include "analysis/simulation_run.h"
#include "app/run_tasks.h"

namespace app {

ExecutorRuns::ExecutorRuns(std::unique_ptr<RunExecutor> executor, int threads, std::filesystem::path work_dir,
                           bool retry)
    : executor_(std::move(executor)), threads_(threads), work_dir_(std::move(work_dir)), retry_(retry) {}

void ExecutorRuns::make(const std::vector<RunOptions>& requests) {
  std::vector<RunOptions> todo;
  std::set<std::filesystem::path> folders;
  for (const RunOptions& r : requests)
    if (!failed_.contains(r.out_dir) && folders.insert(r.out_dir).second && !run_complete_for(r)) todo.push_back(r);
  if (todo.empty()) return;
  std::filesystem::create_directories(work_dir_ / "logs");
  std::fprintf(stderr, "bucketdem: making %zu run%s (logs in %s)\n", todo.size(), todo.size() == 1 ? "" : "s",
               (work_dir_ / "logs").string().c_str());
  std::map<std::filesystem::path, std::string> failed_piles;  // by log; a run whose pile failed is not started
  const std::filesystem::path logs = work_dir_ / "logs";
  for (const TaskOutcome& o : run_tasks(*executor_, pile_tasks(todo, work_dir_ / "piles", logs, threads_), retry_))
    if (!o.succeeded) failed_piles[o.log] = o.name + ": " + o.state + ", log " + o.log.string();
  if (interrupted()) throw RunsInterrupted{};
  std::vector<RunOptions> digs;
  for (const RunOptions& r : todo) {
    const auto pile = failed_piles.find(pile_log(logs, pile_key(r)));
    if (pile == failed_piles.end()) digs.push_back(r);
    else failed_[r.out_dir] = "its pile could not be made (" + pile->second + ")";
  }
  std::vector<RunTask> tasks;
  for (const RunOptions& r : digs) tasks.push_back(dig_task(r, logs, threads_));
  const std::vector<TaskOutcome> outcomes = run_tasks(*executor_, tasks, retry_);
  if (interrupted()) throw RunsInterrupted{};
  for (size_t k = 0; k < digs.size(); ++k)
    if (!outcomes[k].succeeded) failed_[digs[k].out_dir] = outcomes[k].state + ", log " + outcomes[k].log.string();
}

analysis::Record ExecutorRuns::record(const RunOptions& r) {
  make({r});
  if (const auto f = failed_.find(r.out_dir); f != failed_.end())
    throw std::runtime_error("the run " + r.out_dir.string() + " failed: " + f->second);
  return analysis::load_run(r.out_dir).record;
}

}  // namespace app
