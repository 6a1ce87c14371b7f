// The command-line options that choose where a command's runs are made (--executor,
// --jobs, the Slurm options, --retry), shared by campaign, diagnose and calibrate.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/cli.h"
#include "app/run_executor.h"

namespace app {

struct ExecutorOptions {
  std::string executor = "local";     // "local" or "slurm"
  int jobs = 1;                       // local: runs at once
  std::string partition, time_limit;  // slurm: sbatch --partition, --time
  std::vector<std::string> sbatch_extra;
  double poll_s = 5.0;                // slurm: seconds between squeue calls
  bool retry = false;                 // the failed tasks once more
  // runs go to child processes or a cluster (otherwise the command makes them itself,
  // one after another)
  bool spawns_runs() const { return executor == "slurm" || jobs > 1; }
};

// --executor, --jobs, --retry and the Slurm options, in their own group of the help
void add_executor_options(CLI::App& app, ExecutorOptions& e);

// the threads of each run: `given` if > 0, else local: the cores / jobs (at least 1), slurm 1
int threads_per_run(const ExecutorOptions& e, int given);

// slurm_dir: the job scripts and Slurm's own logs (on the shared filesystem)
std::unique_ptr<RunExecutor> make_executor(const ExecutorOptions& e, int threads, const std::filesystem::path& slurm_dir);

}  // namespace app
