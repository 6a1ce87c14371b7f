// bucketdem diagnose-campaign: records of several series (scenes), each with its own baselines,
// diagnosed together: physical effects shared and fitted jointly, instrumental ones per record
// (docs/analysis.md, "A campaign of several series").
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "analysis/campaign_diagnosis.h"
#include "analysis/campaign_report.h"
#include "app/analysis_command_support.h"
#include "app/cli.h"
#include "app/commands.h"
#include "app/diagnosis_setup.h"
#include "scene/atomic_file.h"
#include "scene/config.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Diagnoses a campaign: records of several series (scenes that differ in the pile height,
the start height, the trajectory), each with its own baseline runs, together. Each record is
first diagnosed alone (`bucketdem diagnose`: what it names on its own, instrumental effects
included, is the record's: a rig may re-zero its cells between records). Every physical
candidate is re-simulated on every record's scene and fitted jointly: one value shared by all
records, each record's own instrumental terms refitted at every value, its evidence the sum of
the records' chi-squares. The best is named when that evidence is strong and the value
significant, and when, held at the joint value, it lowers the records' errors on new piles of
every scene and makes none worse; otherwise it is a suspect. A campaign of three records can
thus name an effect that no record alone shows. The file (docs/analysis.md):

  records:
    - name: series-1                 # the report's label
      scene: ../scenes/small-dig.yaml
      measured: m1.csv               # or a list: a series of records of the same dig
      runs: [base/1-1, base/1-2]     # its baseline runs (run directories)

Paths are relative to the campaign file. Each record's re-simulations go to RUNS_DIR/NAME/.
A record without a scene is not re-simulated: its physical candidates are skipped.
)";

constexpr const char* kFooter = R"(Exit codes: 0 diagnosis written (see its verdict), 2 bad command line, 3 bad campaign,
measured or run file (the message names the file, line and key).
)";

struct CampaignCommandLine {
  std::string campaign, candidates, out, json, runs_dir, cache = "output/cache";
  int threads = 0;
  long long probe_piles = 3, probe_extensions = 1, confirm_piles = 3, max_effects = 2;
  bool unweighted = false;
  ExecutorOptions run_on;
};

void add_options(CLI::App& app, CampaignCommandLine& c) {
  app.add_option("CAMPAIGN", c.campaign, "the campaign file (YAML: records, each a name, scene, measured, runs)")
      ->required();
  add_text(app, "--candidates", c.candidates, "LIST", "comma-separated catalogue names (default: all)");
  add_integer(app, "--max-effects", c.max_effects, 1, 5, "each record's own forward selection stops after N effects");
  add_text(app, "--out", c.out, "DIR", "report.md, campaign.json (default output/diagnose-campaign/<name of CAMPAIGN>)");
  add_text(app, "--json", c.json, "FILE", "also write the campaign JSON to FILE (\"-\": stdout)");
  add_text(app, "--runs-dir", c.runs_dir, "DIR", "where the re-simulations go, RUNS_DIR/NAME per record (default OUT/runs)");
  add_text(app, "--cache", c.cache, "DIR", "the pile cache of the re-simulations");
  add_integer(app, "--threads", c.threads, 0, 1024, "threads of each re-simulation (0: all; with --jobs N: the cores / N)");
  add_integer(app, "--probe-piles", c.probe_piles, 1, 100,
              "probe each physical candidate on the piles of each record's first N baseline runs (bucketdem "
              "diagnose --help)");
  add_integer(app, "--probe-extensions", c.probe_extensions, 0, 10,
              "a fit at the edge of its probes is probed one step further out, at most N times per candidate");
  add_integer(app, "--confirm-piles", c.confirm_piles, 0, 100,
              "confirm each record's own effects and the shared one on N new piles of each scene (seeds 100001, ...; "
              "0: no confirmation)");
  add_flag(app, "--unweighted", c.unweighted, "every sample counts the same in the fits (bucketdem diagnose --help)");
  add_executor_options(app, c.run_on);
}

std::vector<std::string> strings(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) out.push_back(p.string());
  return out;
}

// the campaign file's records, as the setups of their diagnoses
std::vector<DiagnosisSetup> read_campaign(const CampaignCommandLine& c, const std::vector<std::string>& candidates,
                                          const std::filesystem::path& runs_dir, std::vector<std::string>& names) {
  const scene::Config cfg = scene::Config::load(c.campaign);
  std::vector<DiagnosisSetup> setups;
  for (const scene::Config& r : cfg.list("records")) {
    const std::string name = r.require<std::string>("name", {}, "", "the record's label in the report");
    for (const std::string& known : names)
      if (known == name) r.fail("name", "'" + name + "' names two records");
    if (name.empty() || name.find('/') != std::string::npos) r.fail("name", "must be a non-empty folder name");
    names.push_back(name);
    DiagnosisSetup s;
    // without a scene the record's physical candidates are skipped (no re-simulation)
    if (const auto scene = r.get_file("scene", "the scene the record's baseline runs were made from"))
      s.scene = scene->string();
    s.measured = strings(r.require_paths("measured", false, "the measured record, or a series of the same dig"));
    s.runs = strings(r.require_paths("runs", true, "the record's baseline runs (bucketdem run output directories)"));
    s.runs_dir = runs_dir / name;
    s.cache = c.cache;
    s.threads = c.threads;
    s.probe_piles = c.probe_piles;
    s.confirm_piles = c.confirm_piles;
    s.candidates = candidates;
    s.run_on = c.run_on;
    r.reject_unused();
    setups.push_back(std::move(s));
  }
  if (setups.empty()) cfg.fail("records", "a campaign needs at least one record");
  cfg.reject_unused();
  return setups;
}

}  // namespace

int diagnose_campaign_command(const Args& args) {
  CampaignCommandLine c;
  CLI::App app(kDescription, "bucketdem diagnose-campaign");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  const std::vector<std::string> candidates = split_candidates(c.candidates);
  const std::filesystem::path out_dir = out_dir_or_default(c.out, "diagnose-campaign", c.campaign);
  std::vector<std::string> names;
  const std::vector<DiagnosisSetup> setups =
      read_campaign(c, candidates, c.runs_dir.empty() ? out_dir / "runs" : std::filesystem::path(c.runs_dir), names);
  std::vector<std::unique_ptr<PreparedDiagnosis>> prepared;
  std::vector<analysis::CampaignRecord> records;
  for (std::size_t r = 0; r < setups.size(); ++r) {
    prepared.push_back(prepare_diagnosis(setups[r]));
    records.push_back({names[r], prepared.back()->input});
  }
  analysis::DiagnosisOptions options;
  options.max_effects = static_cast<std::size_t>(c.max_effects);
  options.max_probe_extensions = static_cast<std::size_t>(c.probe_extensions);
  options.weighted = !c.unweighted;
  options.confirm_on_new_piles = c.confirm_piles > 0;
  const analysis::CampaignDiagnosis d = analysis::diagnose_campaign(records, options);
  std::vector<analysis::DiagnosisReportInput> reports;
  for (std::size_t r = 0; r < setups.size(); ++r)
    reports.push_back({joined(setups[r].measured), setups[r].runs, &prepared[r]->aligned, &d.records[r]});
  scene::create_output_folder(out_dir);
  scene::write_file_atomically(out_dir / "report.md", analysis::campaign_markdown(d, reports));
  const std::string json = scene::json_text(analysis::campaign_json(d, reports)) + "\n";
  scene::write_file_atomically(out_dir / "campaign.json", json);
  if (c.json == "-") {
    std::fputs(json.c_str(), stdout);
    return kExitOk;
  }
  if (!c.json.empty()) scene::write_file_atomically(c.json, json);
  std::printf("diagnose-campaign: %s\n  report: %s\n", analysis::campaign_summary(d).c_str(),
              (out_dir / "report.md").string().c_str());
  return kExitOk;
}

}  // namespace app
