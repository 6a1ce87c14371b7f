#include "app/executor_options.h"

#include <algorithm>
#include <cstdio>
#include <thread>

namespace app {

std::vector<std::string> take_sbatch_args(Args& args) {
  static const std::string kFlag = "--sbatch-arg", kJoined = "--sbatch-arg=";
  std::vector<std::string> values;
  Args rest;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == kFlag && i + 1 < args.size()) values.push_back(args[++i]);
    else if (args[i].starts_with(kJoined)) values.push_back(args[i].substr(kJoined.size()));
    else rest.push_back(args[i]);
  }
  args = rest;
  return values;
}

std::string with_executor_help(const char* help) {
  static const std::string kPlace = "{executor options}\n";
  std::string text = help;
  if (const size_t at = text.find(kPlace); at != std::string::npos) text.replace(at, kPlace.size(), kExecutorHelp);
  return text;
}

bool read_executor_options(Options& o, ExecutorOptions& e) {
  e.executor = o.text("--executor", e.executor);
  e.jobs = static_cast<int>(o.integer("--jobs", 1, 1, 256));
  e.retry = o.flag("--retry");
  e.partition = o.text("--partition", "");
  e.time_limit = o.text("--time-limit", "");
  e.poll_s = static_cast<double>(o.integer("--poll-s", 5, 1, 3600));
  if (e.executor == "local" || e.executor == "slurm") return true;
  std::fprintf(stderr, "bucketdem: --executor must be local or slurm, got '%s'\n", e.executor.c_str());
  return false;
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
