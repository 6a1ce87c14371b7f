// `bucketdem calibrate` through the binary: command-line errors and their exit
// codes (no simulation is started), and the shared cached scene simulator
// reusing a complete run directory instead of running the scene again. Real
// scene runs take minutes and are not part of these tests; the fit itself is
// tested with the analytic surrogate in tests/analysis/calibration_test.cpp.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../analysis/surrogate_dig.h"
#include "analysis/measured_csv.h"
#include "analysis/measured_metadata.h"
#include "analysis/synthesis.h"
#include "app/cached_scene_simulator.h"
#include "app/run_scene.h"
#include "app/run_settings.h"
#include "dem/state_hash.h"
#include "run_binary.h"
#include "scene/config.h"
#include "scene/pile_scene.h"

namespace {

using app_test::Result;
using app_test::run;

class CalibrateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("bucketdem-calibrate-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    const analysis::SyntheticMeasurement m =
        analysis::synthesize(analysis::testing::surrogate_simulation_run({}, 4242), analysis::SynthesisOptions{});
    analysis::write_measured_csv(dir_ / "m.csv", m.record);
    analysis::write_measured_metadata(dir_ / "m.meta.yaml", m.metadata);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string scene() const { return std::string(BUCKETDEM_SOURCE_DIR) + "/scenes/small-dig.yaml"; }

  std::filesystem::path dir_;
};

TEST_F(CalibrateCommand, HelpDocumentsEveryOptionAndTheExitCodes) {
  const Result r = run("calibrate --help");
  EXPECT_EQ(r.code, 0);
  for (const char* option : {"--measured", "--scene", "--param", "--max-runs", "--set", "--out", "--json", "--threads",
                             "--cache", "Exit codes"})
    EXPECT_NE(r.output.find(option), std::string::npos) << option;
  EXPECT_NE(run("--help").output.find("  calibrate "), std::string::npos) << "listed in the command table";
}

TEST_F(CalibrateCommand, BadCommandLinesExitWithTwo) {
  const std::string m = " --measured " + path("m.csv") + " --scene " + scene();
  EXPECT_EQ(run("calibrate").code, 2);
  EXPECT_EQ(run("calibrate --scene " + scene() + " --param interface_friction").code, 2) << "no --measured";
  EXPECT_EQ(run("calibrate --measured " + path("m.csv") + " --param interface_friction").code, 2) << "no --scene";
  EXPECT_EQ(run("calibrate" + m).code, 2) << "no --param";
  EXPECT_EQ(run("calibrate" + m + " --param interface_friction --bogus").code, 2);
  EXPECT_EQ(run("calibrate" + m + " --param interface_friction --max-runs 0").code, 2);
  const Result typo = run("calibrate" + m + " --param interface_fricton");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.output.find("did you mean interface_friction"), std::string::npos) << typo.output;
  const Result instrumental = run("calibrate" + m + " --param sensor_gain");
  EXPECT_EQ(instrumental.code, 2);
  EXPECT_NE(instrumental.output.find("re-simulating cannot calibrate it"), std::string::npos) << instrumental.output;
  const Result bounds = run("calibrate" + m + " --param interface_friction=1:60");
  EXPECT_EQ(bounds.code, 2);
  EXPECT_NE(bounds.output.find("catalogue range"), std::string::npos) << bounds.output;
  EXPECT_EQ(run("calibrate" + m + " --param interface_friction --param interface_friction=10:20").code, 2)
      << "a parameter twice";
  EXPECT_EQ(run("calibrate --measured " + path("m.csv") + " --measured " + path("m.csv") + " --measured " +
                path("m.csv") + " --scene " + scene() + " --scene " + scene() + " --param density")
                .code,
            2)
      << "three records, two scenes";
}

TEST_F(CalibrateCommand, MissingOrBadFilesExitWithThree) {
  const Result no_scene = run("calibrate --measured " + path("m.csv") + " --scene " + path("nowhere.yaml") +
                              " --param interface_friction");
  EXPECT_EQ(no_scene.code, 3);
  EXPECT_NE(no_scene.output.find("nowhere.yaml"), std::string::npos) << no_scene.output;
  const Result no_record = run("calibrate --measured " + path("nowhere.csv") + " --scene " + scene() +
                               " --param interface_friction --out " + path("out"));
  EXPECT_EQ(no_record.code, 3);
  EXPECT_NE(no_record.output.find("nowhere.csv"), std::string::npos) << no_record.output;
  // a scene the run cannot read: the first trial's run fails before any simulation
  std::ofstream(path("bad.yaml")) << "no_such_section: {x: 1}\n";
  const Result bad_scene = run("calibrate --measured " + path("m.csv") + " --scene " + path("bad.yaml") +
                               " --param interface_friction --out " + path("out"));
  EXPECT_EQ(bad_scene.code, 3) << bad_scene.output;
  EXPECT_NE(bad_scene.output.find("calibrate"), std::string::npos) << bad_scene.output;
}

TEST_F(CalibrateCommand, TheSceneSimulatorReusesACompleteRunDirectory) {
  // the directory a run of this scene with these overrides goes to (run-HASH)
  const std::string scene_path = std::string(BUCKETDEM_SOURCE_DIR) + "/scenes/small-dig.yaml";
  const std::vector<std::string> base = {"seed=3"}, trial = {"contact.particle_bucket.friction_deg=30"};
  const std::vector<std::string> overrides = {"seed=3", "contact.particle_bucket.friction_deg=30"};
  const std::string key = scene_path + "\nseed=3\ncontact.particle_bucket.friction_deg=30\n";
  const std::filesystem::path run_dir = dir_ / "runs" / ("run-" + scene::hex_key(dem::text_hash(key)));
  const analysis::SimulationRun made = analysis::testing::surrogate_simulation_run({}, 3);
  // what `bucketdem run` leaves in a finished run: its request, and run.json saying complete
  // with the hash of the scene it ran and the key of its pile
  const scene::Config cfg = scene::Config::load(scene_path, overrides);
  const std::string scene_hash = scene::hex_key(app::scene_hash(cfg));
  const std::string pile_key = scene::hex_key(app::read_run_settings(cfg).pile.key);
  const auto write_run = [&](bool complete, const std::string& hash, const std::string& pile) {
    analysis::testing::write_run_dir(run_dir, made);
    app::write_run_request(run_dir, scene_path, overrides);
    std::ifstream in(run_dir / "run.json");
    std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // the surrogate's run.json has a scene_hash and a pile without key: set them
    const auto replace = [&](const std::string& from, const std::string& to) {
      const size_t at = json.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      json.replace(at, from.size(), to);
    };
    replace("\"scene_hash\": \"abc123\"", "\"scene_hash\": \"" + hash + "\"");
    replace("\"pile\": {", "\"pile\": {\"key\": \"" + pile + "\", ");
    json.insert(json.find('{') + 1, std::string("\n  \"complete\": ") + (complete ? "true," : "false,"));
    std::ofstream(run_dir / "run.json") << json;
  };
  app::RunOptions request;
  request.scene = scene_path;
  request.overrides = overrides;
  request.out_dir = run_dir;
  write_run(true, scene_hash, pile_key);
  ASSERT_TRUE(app::run_complete_for(request));
  const analysis::Simulator simulate = app::cached_scene_simulator(scene_path, base, dir_ / "runs", path("cache"), 1, false);
  const analysis::Record r = simulate(trial);
  ASSERT_EQ(r.size(), made.record.size()) << "the run directory was read, not re-run";
  EXPECT_NEAR(r.force(analysis::Component::horizontal)[r.size() / 2],
              made.record.force(analysis::Component::horizontal)[r.size() / 2], 1e-9);
  // not reused: an interrupted run (run.json not complete), a run of the scene file as it
  // was before an edit (another scene hash), a run whose pile another engine made (another key)
  write_run(false, scene_hash, pile_key);
  EXPECT_FALSE(app::run_complete_for(request));
  write_run(true, "0123456789abcdef", pile_key);
  EXPECT_FALSE(app::run_complete_for(request));
  write_run(true, scene_hash, "0123456789abcdef");
  EXPECT_FALSE(app::run_complete_for(request));
}

}  // namespace
