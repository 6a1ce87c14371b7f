// Where the runs a command spends are made: on this machine, several side by side, or as
// the tasks of a Slurm job array. A task is one `bucketdem` command line; its results are
// the files it writes in its run folder (content-addressed: a complete one is reused),
// so every executor gives the same bits for the same tasks.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"

namespace app {

struct RunTask {
  std::string name;             // for messages
  Args arguments;               // of the bucketdem executable, e.g. {"run", SCENE, "--out", DIR, ...}
  std::filesystem::path log;    // its stdout and stderr
};

struct TaskOutcome {
  std::string name;
  bool succeeded = false;
  std::string state;            // "done", or why not: "exit 3", "FAILED", "CANCELLED", "TIMEOUT", ...
  std::filesystem::path log;
};

class RunExecutor {
 public:
  virtual ~RunExecutor() = default;
  // runs every task, returns one outcome per task in their order; stops early (the
  // unfinished ones "cancelled") on SIGINT
  virtual std::vector<TaskOutcome> run(const std::vector<RunTask>& tasks) = 0;
};

// at most `jobs` tasks at once, each a child process of this one
std::unique_ptr<RunExecutor> local_executor(int jobs);

struct SlurmSettings {
  int cpus_per_task = 1;
  std::string partition;              // empty: the cluster's default
  std::string time_limit;             // sbatch --time, e.g. "2:00:00"; empty: the partition's
  std::vector<std::string> extra;     // further sbatch arguments, as given
  double poll_s = 5.0;                // how often squeue is asked
  std::filesystem::path work_dir;     // the job script and Slurm's own logs; on the shared filesystem
};

// one job array per call of run(), submitted with sbatch, followed with squeue, its
// tasks' final states from sacct (or scontrol where the cluster keeps no accounting)
std::unique_ptr<RunExecutor> slurm_executor(const SlurmSettings& settings);

// the path of the running bucketdem executable (what the tasks run)
std::filesystem::path own_executable();

// `text` quoted for a POSIX shell
std::string shell_quoted(const std::string& text);

// set by SIGINT while an executor waits (installed by run())
bool interrupted();
void watch_interrupts();

}  // namespace app
