#include "app/diagnosis_setup.h"

#include <algorithm>
#include <optional>
#include <set>
#include <sstream>

#include "analysis/prediction_band.h"
#include "app/cached_scene_simulator.h"
#include "app/cli.h"
#include "app/scene_effect_values.h"
#include "scene/input_error.h"

namespace app {
namespace {

// the re-simulations: in this process, or through the executor (made at once where the
// diagnosis knows them in advance)
void set_simulator(analysis::DiagnosisInput& input, SceneRequests requests, const ExecutorOptions& run_on) {
  if (!run_on.spawns_runs()) {
    input.simulator = cached_scene_simulator(requests);
    return;
  }
  requests.threads = threads_per_run(run_on, requests.threads);
  auto runs = std::make_shared<ExecutorRuns>(make_executor(run_on, requests.threads, requests.runs_dir / "slurm"),
                                             requests.threads, requests.runs_dir, run_on.retry);
  input.simulator = executor_scene_simulator(requests, runs);
  input.prepare_runs = executor_scene_batch(requests, runs);
}

// what the baseline runs give the diagnosis
struct Baseline {
  std::vector<analysis::Record> records;
  std::vector<double> unit_weights;                   // the runs' piles
  std::vector<std::string> overrides;                 // the first run's, its seed left out
  std::vector<std::vector<std::string>> pile_seeds;  // "seed=N" of the first probe_piles runs
  std::set<std::string> seeds;                       // "seed=N" of every run
};

Baseline load_baseline(const std::vector<std::string>& runs, long long probe_piles) {
  Baseline b;
  auto is_seed = [](const std::string& o) { return o.rfind("seed=", 0) == 0; };
  for (const std::string& r : runs) {
    analysis::SimulationRun run = analysis::load_run(r);
    const auto seed_override = std::find_if(run.metadata.overrides.begin(), run.metadata.overrides.end(), is_seed);
    if (b.records.empty()) {
      b.overrides = run.metadata.overrides;
      std::erase_if(b.overrides, is_seed);
    }
    // a run's seed: its override, else the one run.json records; a run without one is skipped as a probe pile
    std::optional<std::string> seed;
    if (seed_override != run.metadata.overrides.end()) seed = *seed_override;
    else if (run.metadata.seed) seed = "seed=" + std::to_string(*run.metadata.seed);
    if (seed && static_cast<long long>(b.pile_seeds.size()) < probe_piles) b.pile_seeds.push_back({*seed});
    if (seed) b.seeds.insert(*seed);
    if (run.metadata.pile.bulk_unit_weight_kN_m3) b.unit_weights.push_back(*run.metadata.pile.bulk_unit_weight_kN_m3);
    b.records.push_back(std::move(run.record));
  }
  return b;
}

}  // namespace

std::vector<std::string> split_candidates(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) continue;
    if (!analysis::find_effect(item)) throw usage_error("--candidates: " + analysis::unknown_effect_message(item));
    out.push_back(item);
  }
  return out;
}

std::unique_ptr<PreparedDiagnosis> prepare_diagnosis(const DiagnosisSetup& setup) {
  if (!setup.scene.empty() && !std::filesystem::exists(setup.scene))
    throw scene::InputError("--scene " + setup.scene + ": no such file");
  auto p = std::make_unique<PreparedDiagnosis>();
  for (const std::string& m : setup.measured) p->series.push_back(analysis::load_measured(m));
  const Baseline baseline = load_baseline(setup.runs, setup.probe_piles);
  p->aligned = analysis::align_for_comparison(p->series, baseline.records);
  analysis::DiagnosisInput& input = p->input;
  input.aligned = &p->aligned;
  input.metadata = analysis::series_metadata(p->series);
  if (!baseline.unit_weights.empty()) {
    const analysis::ReplicateSpread spread = analysis::replicate_spread(baseline.unit_weights, p->series.size());
    input.simulated_bulk_unit_weight_kN_m3 = spread.mean;
    input.simulated_bulk_unit_weight_scatter_kN_m3 = spread.next_sigma;
  }
  input.candidates = setup.candidates;
  input.probe_piles = baseline.pile_seeds;
  for (long long seed = 100001; static_cast<long long>(input.confirmation_piles.size()) < setup.confirm_piles; ++seed)
    if (!baseline.seeds.contains("seed=" + std::to_string(seed)))
      input.confirmation_piles.push_back({"seed=" + std::to_string(seed)});
  // physical candidates: the scene re-run with the first baseline run's overrides and
  // seed plus the candidate's; each run in its own folder, reused when complete
  if (!setup.scene.empty()) {
    input.scene_values = scene_effect_values(setup.scene, baseline.overrides);
    const SceneRequests requests{setup.scene, baseline.overrides, setup.runs_dir, setup.cache, setup.threads, true,
                                 std::vector<std::filesystem::path>(setup.runs.begin(), setup.runs.end())};
    set_simulator(input, requests, setup.run_on);
  }
  return p;
}

}  // namespace app
