#include "app/run_tasks.h"

#include <cstdio>
#include <set>

#include "app/run_settings.h"
#include "scene/config.h"
#include "scene/pile_scene.h"

namespace app {

Args run_arguments(const RunOptions& r, int threads, bool pile_only) {
  const std::string cache = std::filesystem::absolute(r.cache_dir).string();
  const std::string out = std::filesystem::absolute(r.out_dir).string();
  if (!pile_only && std::filesystem::exists(r.out_dir / "checkpoint.bin"))  // a run stopped part-way: continued
    return {"run", "--resume", out, "--cache", cache, "--threads", std::to_string(threads)};
  Args a{"run", std::filesystem::absolute(r.scene).string(), "--out", out, "--cache", cache,
         "--threads", std::to_string(threads)};
  if (pile_only) a.push_back("--pile-only");
  if (std::filesystem::exists(r.out_dir)) a.push_back("--force");  // a failed run or another request: made again
  for (const std::string& o : r.overrides) a.insert(a.end(), {"--set", o});
  return a;
}

std::string pile_key(const RunOptions& r) {
  return scene::hex_key(read_run_settings(scene::Config::load(r.scene, r.overrides)).pile.key);
}

std::filesystem::path pile_log(const std::filesystem::path& logs_dir, const std::string& key) {
  return logs_dir / ("pile-" + key + ".log");
}

std::vector<RunTask> pile_tasks(const std::vector<RunOptions>& requests, const std::filesystem::path& piles_dir,
                                const std::filesystem::path& logs_dir, int threads) {
  std::set<std::string> keys;
  std::vector<RunTask> tasks;
  for (const RunOptions& r : requests) {
    const std::string key = pile_key(r);
    if (std::filesystem::exists(r.cache_dir / "piles" / ("pile-" + key + ".ckpt")) || !keys.insert(key).second)
      continue;
    RunOptions pile = r;
    pile.out_dir = piles_dir / key;
    tasks.push_back({"pile " + key + " (" + r.out_dir.filename().string() + ")", run_arguments(pile, threads, true),
                     pile_log(logs_dir, key)});
  }
  return tasks;
}

std::vector<TaskOutcome> run_tasks(RunExecutor& executor, const std::vector<RunTask>& tasks, bool retry) {
  std::vector<TaskOutcome> out = executor.run(tasks);
  if (!retry || interrupted()) return out;
  std::vector<RunTask> again;
  std::vector<size_t> where;
  for (size_t k = 0; k < out.size(); ++k)
    if (!out[k].succeeded) again.push_back(tasks[k]), where.push_back(k);
  if (again.empty()) return out;
  std::fprintf(stderr, "bucketdem: %zu task(s) failed; running them once more\n", again.size());
  const std::vector<TaskOutcome> second = executor.run(again);
  for (size_t k = 0; k < where.size(); ++k) out[where[k]] = second[k];
  return out;
}

RunTask dig_task(const RunOptions& r, const std::filesystem::path& logs_dir, int threads) {
  const std::string name = r.out_dir.filename().string();
  return {name, run_arguments(r, threads, false), logs_dir / (name + ".log")};
}

}  // namespace app
