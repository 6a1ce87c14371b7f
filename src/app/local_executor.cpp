// Runs the tasks as child processes of this one, at most `jobs` at once.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <csignal>
#include <cstring>
#include <map>
#include <stdexcept>

#include "app/run_executor.h"

extern char** environ;

namespace app {
namespace {

class LocalExecutor : public RunExecutor {
 public:
  // the executable's path is read now: a rebuild while the tasks run replaces the file, and
  // /proc/self/exe then names the deleted one
  explicit LocalExecutor(int jobs) : jobs_(jobs < 1 ? 1 : jobs), exe_(own_executable().string()) {}

  std::vector<TaskOutcome> run(const std::vector<RunTask>& tasks) override {
    watch_interrupts();
    std::vector<TaskOutcome> out(tasks.size());
    for (size_t k = 0; k < tasks.size(); ++k) out[k] = {tasks[k].name, false, "cancelled", tasks[k].log};
    std::map<pid_t, size_t> running;
    size_t next = 0, ended = 0;
    bool stopping = false;
    while (next < tasks.size() || !running.empty()) {
      while (!interrupted() && next < tasks.size() && static_cast<int>(running.size()) < jobs_) {
        running[start(tasks[next])] = next;
        ++next;
      }
      if (running.empty()) break;  // interrupted before the rest started
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) {
        if (errno == EINTR) {
          if (interrupted() && !stopping) {
            stopping = true;  // start no more; the running ones are stopped (they keep their checkpoints)
            next = tasks.size();
            for (const auto& [child, task] : running) kill(child, SIGINT);
          }
          continue;
        }
        throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
      }
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      TaskOutcome& o = out[it->second];
      o.succeeded = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      o.state = WIFEXITED(status)     ? (o.succeeded ? "done" : "exit " + std::to_string(WEXITSTATUS(status)))
                : WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                      : "ended";
      running.erase(it);
      std::fprintf(stderr, "bucketdem: %s: %s (%zu of %zu tasks ended)\n", o.name.c_str(), o.state.c_str(),
                   ++ended, tasks.size());
    }
    return out;
  }

 private:
  pid_t start(const RunTask& task) {
    std::vector<std::string> argv_text{exe_};
    argv_text.insert(argv_text.end(), task.arguments.begin(), task.arguments.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, task.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
    pid_t pid = 0;
    const int err = posix_spawn(&pid, exe_.c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (err != 0) throw std::runtime_error("cannot start " + exe_ + ": " + std::strerror(err));
    return pid;
  }

  int jobs_;
  std::string exe_;
};

}  // namespace

std::unique_ptr<RunExecutor> local_executor(int jobs) { return std::make_unique<LocalExecutor>(jobs); }

}  // namespace app
