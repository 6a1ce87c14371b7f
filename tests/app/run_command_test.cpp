// The command line of `bucketdem run` and `calibrate-repose`: the positional SCENE is
// found wherever it stands, flags do not swallow it, and errors give the documented codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_binary.h"

namespace {

using app_test::run;

TEST(RunCommandLine, SceneAfterAFlagIsTheSceneNotTheFlagsValue) {
  // a missing scene file is bad input (3); had --quiet swallowed it, the missing SCENE would be usage (2)
  const auto r = run("run --quiet /nonexistent/scene.yaml");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/scene.yaml"), std::string::npos) << r.output;
  EXPECT_EQ(run("calibrate-repose --max-trials 2 /nonexistent/scene.yaml").code, 3);
}

TEST(RunCommandLine, UnknownOptionsAndMissingSceneAreUsageErrors) {
  EXPECT_EQ(run("run --out /tmp/x --bogus " BUCKETDEM_SOURCE_DIR "/scenes/demo.yaml").code, 2);
  EXPECT_EQ(run("run --quiet").code, 2);
  EXPECT_EQ(run("run --resume").code, 2);  // needs the run directory
  EXPECT_EQ(run("run --help").code, 0);
  EXPECT_EQ(run("calibrate-repose --help").code, 0);
}

// the second value of a repeated option was ignored without a word
TEST(RunCommandLine, AnOptionGivenTwiceIsAUsageError) {
  const auto r = run("run --threads 1 --threads 2 " BUCKETDEM_SOURCE_DIR "/scenes/demo.yaml");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("option '--threads' given twice"), std::string::npos) << r.output;
  EXPECT_EQ(run("bench --steps 1 --steps 2").code, 2);
}

TEST(RunCommandLine, ABadMeasuredFileStopsTheRunBeforeAnyWork) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bucketdem-measured-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "m.csv") << "time_s,fx_N\n0,1\n"; }  // no fz_N column, no metadata
  const auto r = run("run " BUCKETDEM_SOURCE_DIR "/scenes/small-dig.yaml --quiet --out " + (dir / "run").string() +
                     " --cache " + (dir / "cache").string() + " --measured " + (dir / "m.csv").string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find(dir.string()), std::string::npos) << "the message names the file: " << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "cache")) << "a pile was started";
  std::filesystem::remove_all(dir);
}

}  // namespace
