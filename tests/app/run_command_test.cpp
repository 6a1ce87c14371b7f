// The command line of `bucketdem run` and `calibrate-repose`: the positional SCENE is
// found wherever it stands, flags do not swallow it, and errors give the documented codes.
#include <gtest/gtest.h>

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

}  // namespace
