// The analysis commands end to end through the bucketdem binary: synthesize a
// measurement with a hidden load-cell gain from a truth run, compare it with
// replicate runs, diagnose it. Run directories are written by the analytic
// surrogate of tests/analysis/surrogate_dig.h in the documented format
// (docs/run-output.md): `bucketdem run` is not needed for the instrumental path.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../analysis/surrogate_dig.h"

#include "run_binary.h"

namespace {

using app_test::Result;
using app_test::run;

class AnalysisCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("bucketdem-cli-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    for (int k = 1; k <= 5; ++k) {
      const auto d = dir_ / ("run" + std::to_string(k));
      analysis::testing::write_run_dir(d, analysis::testing::surrogate_simulation_run({}, static_cast<std::uint64_t>(k)));
      runs_ += ' ';  // not " " + d.string(): GCC 12's -Wrestrict misfires on it at -O3
      runs_ += d.string();
    }
    analysis::testing::write_run_dir(dir_ / "truth", analysis::testing::surrogate_simulation_run({}, 4242));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
  std::string runs_;
};

TEST_F(AnalysisCommands, SynthesizeCompareDiagnoseFindTheHiddenGain) {
  const Result s = run("synthesize --from " + path("truth") + " --effect sensor_gain=1.12 --seed 5 --out " + path("m.csv"));
  ASSERT_EQ(s.code, 0) << s.output;
  EXPECT_TRUE(std::filesystem::exists(path("m.meta.yaml")));
  EXPECT_TRUE(std::filesystem::exists(path("m.truth.json")));

  const Result c = run("compare --measured " + path("m.csv") + runs_ + " --out " + path("report"));
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("differences beyond the scatter"), std::string::npos) << c.output;
  for (const char* f : {"report.md", "report.json", "force_fx.png", "force_fz.png"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "report" / f)) << f;

  const Result d = run("diagnose --measured " + path("m.csv") + " --runs" + runs_ + " --out " + path("diag") + " --json -");
  ASSERT_EQ(d.code, 0) << d.output;
  EXPECT_NE(d.output.find("\"verdict\": \"cause found\""), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("\"effect\": \"sensor_gain\""), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("needs re-simulation"), std::string::npos) << "physical candidates skipped, with the reason";
  EXPECT_TRUE(std::filesystem::exists(dir_ / "diag" / "report.md"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "diag" / "diagnosis_fz.png"));
}

// A series: two records of two truth piles with the same gain, compared and diagnosed as one
TEST_F(AnalysisCommands, ASeriesOfRecordsIsComparedAndDiagnosedAsItsMean) {
  analysis::testing::write_run_dir(dir_ / "truth2", analysis::testing::surrogate_simulation_run({}, 4243));
  ASSERT_EQ(run("synthesize --from " + path("truth") + " --effect sensor_gain=1.12 --seed 5 --out " + path("a.csv")).code, 0);
  ASSERT_EQ(run("synthesize --from " + path("truth2") + " --effect sensor_gain=1.12 --seed 6 --out " + path("b.csv")).code, 0);
  const Result c =
      run("compare --measured " + path("a.csv") + " --measured " + path("b.csv") + runs_ + " --out " + path("report"));
  ASSERT_EQ(c.code, 0) << c.output;
  std::ifstream report(dir_ / "report" / "report.json");
  const std::string json((std::istreambuf_iterator<char>(report)), {});
  EXPECT_NE(json.find("\"measured_records\": 2"), std::string::npos) << json.substr(0, 400);
  const Result d = run("diagnose --measured " + path("a.csv") + " " + path("b.csv") + " --runs" + runs_ + " --out " +
                       path("diag") + " --json -");
  ASSERT_EQ(d.code, 0) << d.output;
  EXPECT_NE(d.output.find("\"measured_records\": 2"), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("\"effect\": \"sensor_gain\""), std::string::npos) << d.output;
}

TEST_F(AnalysisCommands, NullMeasurementHasNoSignificantDiscrepancy) {
  ASSERT_EQ(run("synthesize --from " + path("truth") + " --seed 6 --out " + path("m.csv")).code, 0);
  const Result d = run("diagnose --measured " + path("m.csv") + " --runs" + runs_ + " --out " + path("diag"));
  EXPECT_EQ(d.code, 0) << d.output;
  EXPECT_NE(d.output.find("verdict: no significant discrepancy"), std::string::npos) << d.output;
}

TEST_F(AnalysisCommands, BadInputIsExit3NamingRowAndColumn) {
  ASSERT_EQ(run("synthesize --from " + path("truth") + " --out " + path("m.csv")).code, 0);
  std::ifstream in(path("m.csv"));
  std::string header, first, second, rest;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  rest.assign(std::istreambuf_iterator<char>(in), {});
  in.close();
  second.replace(second.find(',') + 1, second.find(',', second.find(',') + 1) - second.find(',') - 1, "NaN");
  std::ofstream(path("m.csv")) << header << "\n" << first << "\n" << second << "\n" << rest;
  const Result c = run("compare --measured " + path("m.csv") + runs_);
  EXPECT_EQ(c.code, 3) << c.output;
  EXPECT_NE(c.output.find("row 3, column 2 (fx_N): NaN cell"), std::string::npos) << c.output;
  const Result d = run("diagnose --measured " + path("m.csv") + " --runs" + runs_);
  EXPECT_EQ(d.code, 3) << d.output;
  const Result missing = run("compare --measured " + path("m.csv") + " " + path("nowhere"));
  EXPECT_EQ(missing.code, 3) << missing.output;
}

TEST_F(AnalysisCommands, BadCommandLinesAreExit2) {
  EXPECT_EQ(run("synthesize --from " + path("truth") + " --effect sensor_gian=1.1 --out " + path("m.csv")).code, 2);
  EXPECT_EQ(run("synthesize --from " + path("truth")).code, 2) << "no --out";
  const std::string small_dig = std::string(BUCKETDEM_SOURCE_DIR) + "/scenes/small-dig.yaml";
  EXPECT_EQ(run("synthesize --scene " + small_dig + " --out " + path("m.csv")).code, 2) << "--scene needs its pile seed";
  EXPECT_EQ(run("synthesize --scene " + small_dig + " --from " + path("truth") + " --seed 3 --out " + path("m.csv")).code, 2)
      << "one truth only";
  EXPECT_EQ(run("synthesize --from " + path("truth") + " --set seed=2 --out " + path("m.csv")).code, 2)
      << "--set belongs to --scene";
  EXPECT_EQ(run("synthesize --scene /nowhere.yaml --seed 3 --out " + path("m.csv")).code, 3) << "missing scene";
  EXPECT_EQ(run("compare --measured m.csv").code, 2) << "no run";
  EXPECT_EQ(run("compare --measured m.csv r1 --bogus").code, 2);
  EXPECT_EQ(run("diagnose --measured m.csv --runs r1 --candidates sensor_gian").code, 2);
  EXPECT_EQ(run("diagnose --measured m.csv").code, 2) << "no --runs";
}

// A campaign of two records without scenes (instrumental effects only, no re-simulation): each
// record's own gain is its own; a bad campaign file is exit 3 naming the file, line and key
TEST_F(AnalysisCommands, ACampaignKeepsEachRecordsGainItsOwnAndNamesBadKeys) {
  ASSERT_EQ(run("synthesize --from " + path("truth") + " --effect sensor_gain=1.12 --seed 5 --out " + path("a.csv")).code, 0);
  ASSERT_EQ(run("synthesize --from " + path("truth") + " --seed 6 --out " + path("b.csv")).code, 0);
  std::string runs = "[run1, run2, run3, run4, run5]";
  std::ofstream(path("campaign.yaml")) << "records:\n  - name: gained\n    measured: a.csv\n    runs: " << runs
                                       << "\n  - name: plain\n    measured: [b.csv]\n    runs: " << runs << "\n";
  const Result d = run("diagnose-campaign " + path("campaign.yaml") + " --out " + path("camp") + " --json -");
  ASSERT_EQ(d.code, 0) << d.output;
  const auto json = nlohmann::json::parse(d.output);
  EXPECT_EQ(json["verdict"], "cause found");
  ASSERT_EQ(json["records"].size(), 2u);
  EXPECT_EQ(json["records"][0]["record"], "gained");
  EXPECT_NE(json["records"][0].dump().find("\"effect\":\"sensor_gain\""), std::string::npos);
  EXPECT_EQ(json["records"][1]["verdict"], "no significant discrepancy");
  EXPECT_TRUE(json["named"].is_null()) << "no physical candidate without scenes";
  EXPECT_TRUE(std::filesystem::exists(dir_ / "camp" / "report.md"));

  std::ofstream(path("bad.yaml")) << "records:\n  - name: a\n    mesured: a.csv\n    measured: a.csv\n    runs: " << runs << "\n";
  const Result bad = run("diagnose-campaign " + path("bad.yaml") + " --out " + path("camp2"));
  EXPECT_EQ(bad.code, 3) << bad.output;
  EXPECT_NE(bad.output.find("bad.yaml:3"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("mesured"), std::string::npos) << bad.output;
  std::ofstream(path("missing.yaml")) << "records:\n  - name: a\n    measured: a.csv\n    runs: [run1, nowhere]\n";
  const Result missing = run("diagnose-campaign " + path("missing.yaml") + " --out " + path("camp3"));
  EXPECT_EQ(missing.code, 3) << missing.output;
  EXPECT_NE(missing.output.find("runs[1]"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("nowhere"), std::string::npos) << missing.output;
}

TEST_F(AnalysisCommands, EveryCommandHasHelp) {
  for (const char* command : {"compare", "synthesize", "diagnose", "diagnose-campaign"}) {
    const Result h = run(std::string(command) + " --help");
    EXPECT_EQ(h.code, 0) << command;
    EXPECT_NE(h.output.find("usage: bucketdem " + std::string(command)), std::string::npos) << h.output;
  }
  const Result s = run("synthesize --help");
  for (const char* option : {"--from", "--out", "--effect", "--noise-N", "--spikes", "--spike-amplitude-N", "--seed"})
    EXPECT_NE(s.output.find(option), std::string::npos) << option;
}

}  // namespace
