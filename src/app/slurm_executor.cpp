// Runs the tasks as one Slurm job array: a job script with one case per task, submitted
// with sbatch, followed with squeue until no task is pending or running, the final
// states from sacct, or from scontrol where the cluster keeps no accounting.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>

#include "app/run_executor.h"

namespace app {
namespace {

struct Captured {
  int status = -1;  // the shell's exit status
  std::string text;
};

Captured capture(const std::string& command) {
  Captured c;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return c;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) c.text.append(buffer, n);
  const int status = pclose(pipe);
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// the value of `key=` in a line of scontrol's one-line output
std::string field(const std::string& line, const std::string& key) {
  const size_t at = line.find(" " + key + "=");
  if (at == std::string::npos) return "";
  const size_t begin = at + key.size() + 2, end = line.find(' ', begin);
  return line.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

class SlurmExecutor : public RunExecutor {
 public:
  explicit SlurmExecutor(SlurmSettings s) : s_(std::move(s)) {}

  std::vector<TaskOutcome> run(const std::vector<RunTask>& tasks) override {
    if (tasks.empty()) return {};
    watch_interrupts();
    const std::filesystem::path script = write_script(tasks);
    const std::string job = submit(script, tasks.size());
    std::fprintf(stderr, "bucketdem: %zu task(s) submitted as Slurm job array %s\n", tasks.size(), job.c_str());
    const bool cancelled = !wait_for(job, tasks.size());
    std::map<int, std::pair<std::string, std::string>> states = final_states(job);
    std::vector<TaskOutcome> out;
    for (size_t k = 0; k < tasks.size(); ++k) {
      const auto it = states.find(static_cast<int>(k));
      TaskOutcome o{tasks[k].name, false, cancelled ? "CANCELLED" : "unknown", tasks[k].log};
      if (it != states.end()) {
        o.succeeded = it->second.first == "COMPLETED" && it->second.second == "0:0";
        o.state = o.succeeded ? "done" : it->second.first + " (exit " + it->second.second + ")";
      }
      out.push_back(o);
    }
    return out;
  }

 private:
  std::filesystem::path write_script(const std::vector<RunTask>& tasks) {
    std::filesystem::create_directories(s_.work_dir);
    const std::filesystem::path path = s_.work_dir / ("bucketdem-array-" + std::to_string(++arrays_) + ".sh");
    std::ofstream f(path);
    f << "#!/bin/sh\n# bucketdem's job array: task N runs case N\ncase \"$SLURM_ARRAY_TASK_ID\" in\n";
    const std::string exe = shell_quoted(own_executable().string());
    for (size_t k = 0; k < tasks.size(); ++k) {
      f << "  " << k << ") exec " << exe;
      for (const std::string& a : tasks[k].arguments) f << ' ' << shell_quoted(a);
      f << " > " << shell_quoted(std::filesystem::absolute(tasks[k].log).string()) << " 2>&1 ;;\n";
    }
    f << "esac\necho \"bucketdem: no task $SLURM_ARRAY_TASK_ID in this array\" >&2\nexit 2\n";
    if (!f) throw std::runtime_error("cannot write the job script " + path.string());
    return path;
  }

  std::string submit(const std::filesystem::path& script, size_t count) {
    std::string command = "sbatch --parsable --job-name=bucketdem --array=0-" + std::to_string(count - 1) +
                          " --cpus-per-task=" + std::to_string(s_.cpus_per_task) + " --output=" +
                          shell_quoted((std::filesystem::absolute(s_.work_dir) / "slurm-%A_%a.out").string());
    // (appended piece by piece: GCC 12 warns falsely on " " + std::string here)
    if (!s_.partition.empty()) command.append(" --partition=").append(shell_quoted(s_.partition));
    if (!s_.time_limit.empty()) command.append(" --time=").append(shell_quoted(s_.time_limit));
    for (const std::string& e : s_.extra) command.append(" ").append(shell_quoted(e));
    command.append(" ").append(shell_quoted(script.string()));
    const Captured c = capture(command);
    const std::vector<std::string> lines = lines_of(c.text);
    if (c.status != 0 || lines.empty()) throw std::runtime_error("sbatch failed: " + c.text);
    const std::string id = lines.back().substr(0, lines.back().find(';'));  // "id" or "id;cluster"
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error("sbatch printed no job id: " + c.text);
    return id;
  }

  // false if interrupted (the array then cancelled)
  bool wait_for(const std::string& job, size_t tasks) {
    size_t reported = tasks;
    for (;;) {
      if (interrupted()) {
        capture("scancel " + job);
        return false;
      }
      const Captured c = capture("squeue -h -r -j " + job + " -o %T");  // -r: a line per array task
      const size_t left = c.status == 0 ? lines_of(c.text).size() : 0;
      if (left == 0) return true;  // none pending or running (or purged)
      if (left != reported)
        std::fprintf(stderr, "bucketdem: job array %s: %zu of %zu tasks done\n", job.c_str(), tasks - left, tasks);
      reported = left;
      for (double waited = 0.0; waited < s_.poll_s && !interrupted(); waited += 0.1)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }

  // per array task: its state and exit code ("0:0")
  std::map<int, std::pair<std::string, std::string>> final_states(const std::string& job) {
    std::map<int, std::pair<std::string, std::string>> out;
    const Captured acct = capture("sacct -n -P -X -j " + job + " --format=JobID,State,ExitCode");
    if (acct.status == 0) {
      for (const std::string& line : lines_of(acct.text)) {  // "123_4|COMPLETED|0:0"
        const size_t us = line.find('_'), bar1 = line.find('|'), bar2 = line.find('|', bar1 + 1);
        if (us == std::string::npos || bar1 == std::string::npos || bar2 == std::string::npos || us > bar1) continue;
        const std::string state = line.substr(bar1 + 1, bar2 - bar1 - 1);
        out[std::stoi(line.substr(us + 1, bar1 - us - 1))] = {state.substr(0, state.find(' ')), line.substr(bar2 + 1)};
      }
      if (!out.empty()) return out;
    }
    const Captured ctl = capture("scontrol show job " + job + " -o");
    for (const std::string& line : lines_of(ctl.text)) {
      const std::string task = field(line, "ArrayTaskId");
      if (task.empty() || task.find_first_not_of("0123456789") != std::string::npos) continue;
      out[std::stoi(task)] = {field(line, "JobState"), field(line, "ExitCode")};
    }
    return out;
  }

  SlurmSettings s_;
  int arrays_ = 0;
};

}  // namespace

std::unique_ptr<RunExecutor> slurm_executor(const SlurmSettings& settings) {
  return std::make_unique<SlurmExecutor>(settings);
}

}  // namespace app
