// bucketdem campaign: a list of scenes run through an executor (app/run_executor.h),
// on this machine or as a Slurm job array. The piles that several runs share first (one
// task each, if missing from the cache), then the runs; complete runs are not run again.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "app/commands.h"
#include "app/executor_options.h"
#include "app/cli.h"
#include "app/output_paths.h"
#include "app/run_executor.h"
#include "app/run_tasks.h"
#include "app/run_scene.h"
#include "app/run_settings.h"
#include "scene/config.h"
#include "scene/atomic_file.h"
#include "scene/json_file.h"
#include "scene/pile_scene.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Runs every SCENE (e.g. scenes/series/*.yaml) as `bucketdem run SCENE --out DIR/NAME`, NAME
the scene file's name without .yaml: first one --pile-only task for each pile that two or
more of the runs need and the cache lacks, then the runs (a run with a pile of its own makes
it first). A run folder that holds a complete run of the same request
is left as it is, one stopped part-way is resumed, one that holds anything else (a failed
run, another request) is cleared and run again. Writes DIR/campaign.json (each scene's run folder, state, log and
state_hash) and DIR/logs/*.log. The results do not depend on the executor.
)";

constexpr const char* kFooter = R"(Ctrl-C stops the campaign: local runs get the signal, a Slurm array is cancelled (scancel).
Exit codes: 0 every run complete, 1 a run failed (its log named), 2 bad command line,
3 bad scene, 5 an output folder cannot be written.
)";

struct CampaignOptions {
  std::vector<std::filesystem::path> scenes;
  std::vector<std::string> overrides;
  std::filesystem::path out_dir = "output/campaign", cache_dir = "output/cache";
  ExecutorOptions run_on;
  int threads = 0;
};

void add_options(CLI::App& app, CampaignOptions& c) {
  app.add_option("SCENE", c.scenes, "the scene files")->required()->type_name("");
  add_path(app, "--out", c.out_dir, "DIR", "campaign folder");
  add_integer(app, "--threads-per-run", c.threads, 1, 1024,
              "OpenMP threads of each run (local default: the cores / --jobs, at least 1; slurm default 1, also "
              "its --cpus-per-task)")
      ->default_str("");
  add_path(app, "--cache", c.cache_dir, "DIR", "where piles are cached");
  add_repeatable(app, "--set", c.overrides, "KEY=VALUE", "an override for every scene");
  add_executor_options(app, c.run_on);
}

// a scene's run: its request and what became of it
struct SceneRun {
  RunOptions request;
  std::string name, state = "to run";
  std::filesystem::path log;
  bool complete = false;
};

void write_campaign_json(const CampaignOptions& c, const std::vector<SceneRun>& runs) {
  auto list = scene::Json::array();
  for (const SceneRun& r : runs) {
    auto item = scene::Json{{"scene", std::filesystem::absolute(r.request.scene).string()},
                            {"run_dir", std::filesystem::absolute(r.request.out_dir).string()},
                            {"state", r.state},
                            {"complete", r.complete},
                            {"log", r.log.empty() ? std::string() : std::filesystem::absolute(r.log).string()}};
    if (r.complete) {
      const scene::Json run = scene::read_json_file(r.request.out_dir / "run.json");
      item["state_hash"] = run.value("state_hash", std::string());
    }
    list.push_back(item);
  }
  scene::write_file_atomically(c.out_dir / "campaign.json",
                               scene::json_text(scene::Json{{"executor", c.run_on.executor}, {"runs", list}}) + "\n");
}

// the runs whose pile another run here also needs: those piles are made first, once. A run
// with a pile of its own makes it in its own task, so that its dig does not wait for the
// campaign's other piles
std::vector<RunOptions> sharing_a_pile(const std::vector<RunOptions>& runs) {
  std::vector<std::string> keys;
  std::map<std::string, int> uses;
  for (const RunOptions& r : runs) keys.push_back(pile_key(r)), ++uses[keys.back()];
  std::vector<RunOptions> out;
  for (size_t k = 0; k < runs.size(); ++k)
    if (uses[keys[k]] > 1) out.push_back(runs[k]);
  return out;
}

int run_campaign(const CampaignOptions& c) {
  require_folder_path("--out", c.out_dir);
  require_folder_path("--cache", c.cache_dir);
  const int threads = threads_per_run(c.run_on, c.threads);
  std::vector<SceneRun> runs;
  for (const std::filesystem::path& scene : c.scenes) {
    SceneRun r;
    r.name = scene.stem().string();
    r.request.scene = scene;
    r.request.overrides = c.overrides;
    r.request.out_dir = c.out_dir / r.name;
    r.request.cache_dir = c.cache_dir;
    r.complete = run_complete_for(r.request);
    if (r.complete) r.state = "complete before (not run again)";
    runs.push_back(r);
  }
  std::filesystem::create_directories(c.out_dir / "logs");
  const std::unique_ptr<RunExecutor> executor = make_executor(c.run_on, threads, c.out_dir / "slurm");
  bool piles_ok = true;
  std::vector<RunOptions> to_run;
  for (const SceneRun& r : runs)
    if (!r.complete) to_run.push_back(r.request);
  const std::vector<RunTask> piles = pile_tasks(sharing_a_pile(to_run), c.out_dir / "piles", c.out_dir / "logs", threads);
  for (const TaskOutcome& o : run_tasks(*executor, piles, c.run_on.retry)) {
    std::printf("campaign: %s: %s\n", o.name.c_str(), o.state.c_str());
    if (!o.succeeded) std::printf("campaign:   log %s\n", o.log.string().c_str()), piles_ok = false;
  }
  std::vector<RunTask> digs;
  std::vector<size_t> of_run;
  for (size_t k = 0; k < runs.size(); ++k) {
    if (runs[k].complete) continue;
    digs.push_back(dig_task(runs[k].request, c.out_dir / "logs", threads));
    runs[k].log = digs.back().log;
    of_run.push_back(k);
  }
  if (piles_ok && !interrupted()) {
    const std::vector<TaskOutcome> done = run_tasks(*executor, digs, c.run_on.retry);
    for (size_t k = 0; k < done.size(); ++k) {
      SceneRun& r = runs[of_run[k]];
      r.state = done[k].state;
      r.complete = done[k].succeeded && run_complete_for(r.request);
    }
  }
  write_campaign_json(c, runs);
  int failed = 0;
  for (const SceneRun& r : runs) {
    std::printf("campaign: %s: %s%s\n", r.name.c_str(), r.state.c_str(),
                r.complete || r.log.empty() ? "" : ("  (log " + r.log.string() + ")").c_str());
    failed += r.complete ? 0 : 1;
  }
  std::printf("campaign: %zu of %zu runs complete; %s\n", runs.size() - static_cast<size_t>(failed), runs.size(),
              (c.out_dir / "campaign.json").string().c_str());
  return failed == 0 ? kExitOk : kExitFailure;
}

}  // namespace

int campaign_command(const Args& args) {
  CampaignOptions c;
  CLI::App app(kDescription, "bucketdem campaign");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  std::set<std::string> names;
  for (const std::filesystem::path& scene : c.scenes)
    if (!names.insert(scene.stem().string()).second)
      throw usage_error("two scenes named " + scene.stem().string() + ": their run folders would clash");
  return run_campaign(c);
}

}  // namespace app
