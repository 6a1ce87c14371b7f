// The command-line options that choose where a command's runs are made (--executor,
// --jobs, the Slurm options, --retry), shared by campaign, diagnose and calibrate.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/options.h"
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

// `help` with its line "{executor options}" replaced by the options' lines
std::string with_executor_help(const char* help);

// The option lines for a command's --help
inline constexpr const char* kExecutorHelp =
    R"(  --executor local     runs on this machine, --jobs N side by side (default)
  --executor slurm     each run a task of a Slurm job array (sbatch; the run folders and
                       the pile cache on a filesystem the nodes share; docs/campaigns.md)
  --jobs N             local: runs at once (default 1: made in this process, one by one)
  --retry              run the failed tasks once more
  --partition P        slurm: sbatch --partition
  --time-limit T       slurm: sbatch --time (e.g. 2:00:00)
  --sbatch-arg ARG     slurm: a further sbatch argument, e.g. --sbatch-arg=--account=X (repeatable)
  --poll-s S           slurm: seconds between squeue calls (default 5)
)";

// takes every --sbatch-arg ARG and --sbatch-arg=ARG out of args (before the strict parser)
std::vector<std::string> take_sbatch_args(Args& args);

// reads the other options from o; false (the message printed) if --executor is neither
// local nor slurm
bool read_executor_options(Options& o, ExecutorOptions& e);

// the threads of each run: `given` if > 0, else local: the cores / jobs (at least 1), slurm 1
int threads_per_run(const ExecutorOptions& e, int given);

// slurm_dir: the job scripts and Slurm's own logs (on the shared filesystem)
std::unique_ptr<RunExecutor> make_executor(const ExecutorOptions& e, int threads, const std::filesystem::path& slurm_dir);

}  // namespace app
