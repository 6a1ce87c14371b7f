// A run's output folder: another run's is refused unless forced, other files never cleared.
#include "app/output_claim.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scene/atomic_file.h"

namespace app {
namespace {

namespace fs = std::filesystem;

class OutputClaim : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bucketdem-claim-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void touch(const fs::path& file) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "x\n";
  }
  fs::path dir_;
};

TEST_F(OutputClaim, AMissingOrEmptyFolderIsTaken) {
  EXPECT_NO_THROW(claim_run_folder("--out", dir_ / "missing", false));
  fs::create_directory(dir_ / "empty");
  EXPECT_NO_THROW(claim_run_folder("--out", dir_ / "empty", false));
}

TEST_F(OutputClaim, AnotherRunIsRefusedUnlessForcedAndThenCleared) {
  const fs::path run = dir_ / "run";
  touch(run / "run.json");
  touch(run / "snapshots" / "dig-0007.vtp");  // a snapshot the new run would not overwrite
  try {
    claim_run_folder("--out", run, false);
    ADD_FAILURE() << "an old run's folder was taken";
  } catch (const scene::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("--out " + run.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(run / "snapshots" / "dig-0007.vtp"));
  claim_run_folder("--out", run, true);
  EXPECT_FALSE(fs::exists(run));
}

TEST_F(OutputClaim, AFolderOfOtherFilesIsNeverCleared) {
  touch(dir_ / "notes" / "thesis.tex");
  EXPECT_THROW(claim_run_folder("--out", dir_ / "notes", true), scene::OutputError);
  EXPECT_TRUE(fs::exists(dir_ / "notes" / "thesis.tex"));
}

}  // namespace
}  // namespace app
