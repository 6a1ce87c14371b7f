// A run's and a render's output folder: another run's (render's) is refused unless forced,
// other files never cleared.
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

// an earlier render's images and the temporary copies a killed render leaves: refused, then
// cleared with force (a render with fewer snapshots would have left dig-0012.png behind)
TEST_F(OutputClaim, AnEarlierRenderIsRefusedUnlessForcedAndThenCleared) {
  const fs::path out = dir_ / "render";
  for (const char* name :
       {"dig-0000.png", "dig-0012.png", "montage.png", "dig.mp4", "dig-0003.png.tmp", "dig.mp4.tmp.mp4"})
    touch(out / name);
  try {
    claim_render_folder("--out", out, false);
    ADD_FAILURE() << "an earlier render's folder was taken";
  } catch (const scene::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("--out " + out.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(out / "dig-0012.png"));
  claim_render_folder("--out", out, true);
  EXPECT_TRUE(fs::is_empty(out));
}

// a run's own folder, or one with a sub-folder, is no render's: refused, forced or not, untouched
TEST_F(OutputClaim, ARenderFolderWithOtherFilesIsNeverCleared) {
  touch(dir_ / "run" / "forces.csv");
  touch(dir_ / "run" / "dig-0000.png");
  EXPECT_THROW(claim_render_folder("--out", dir_ / "run", true), scene::OutputError);
  EXPECT_TRUE(fs::exists(dir_ / "run" / "forces.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "run" / "dig-0000.png"));
  touch(dir_ / "nested" / "images" / "dig-0000.png");
  EXPECT_THROW(claim_render_folder("--out", dir_ / "nested", true), scene::OutputError);
  EXPECT_TRUE(fs::exists(dir_ / "nested" / "images" / "dig-0000.png"));
}

}  // namespace
}  // namespace app
