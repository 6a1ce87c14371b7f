#include "app/executor_options.h"

#include <algorithm>
#include <thread>

namespace app {

void add_executor_options(CLI::App& app, ExecutorOptions& e) {
  const std::string group = "Where the runs are made";
  app.add_option("--executor", e.executor,
                 "local: on this machine, --jobs N side by side; slurm: each run a task of a Slurm job array "
                 "(sbatch; the run folders and the pile cache on a filesystem the nodes share; docs/campaigns.md)")
      ->type_name("E")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->group(group);
  add_integer(app, "--jobs", e.jobs, 1, 256,
              "local: runs at once (diagnose, calibrate: 1 makes them in this process, one by one)")
      ->group(group);
  add_flag(app, "--retry", e.retry, "run the failed tasks once more")->group(group);
  add_text(app, "--partition", e.partition, "P", "slurm: sbatch --partition")->group(group);
  add_text(app, "--time-limit", e.time_limit, "T", "slurm: sbatch --time (e.g. 2:00:00)")->group(group);
  add_repeatable(app, "--sbatch-arg", e.sbatch_extra, "ARG",
                 "slurm: a further sbatch argument; one that starts with '-' joined by '=': --sbatch-arg=--account=X")
      ->group(group);
  app.add_option("--poll-s", e.poll_s, "slurm: seconds between squeue calls")
      ->type_name("S")
      ->transform(integer_in(1, 3600))
      ->group(group);
}

int threads_per_run(const ExecutorOptions& e, int given) {
  if (given > 0) return given;
  if (e.executor == "slurm") return 1;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / e.jobs);
}

std::unique_ptr<RunExecutor> make_executor(const ExecutorOptions& e, int threads, const std::filesystem::path& slurm_dir) {
  if (e.executor == "local") return local_executor(e.jobs);
  SlurmSettings s;
  s.cpus_per_task = threads;
  s.partition = e.partition;
  s.time_limit = e.time_limit;
  s.extra = e.sbatch_extra;
  s.poll_s = e.poll_s;
  s.work_dir = std::filesystem::absolute(slurm_dir);
  return slurm_executor(s);
}

}  // namespace app
