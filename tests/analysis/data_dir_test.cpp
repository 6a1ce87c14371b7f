// The data folder (scene/data_dir.h) and what the effect catalogue takes from it: the bucket
// meshes of the bucket_geometry effect, which a re-simulation must find wherever bucketdem runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "analysis/effect_catalogue.h"
#include "scene/data_dir.h"

namespace {

namespace fs = std::filesystem;

fs::path mesh_of(double value) {
  const std::string assignment = analysis::scene_override(*analysis::find_effect("bucket_geometry"), value);
  return assignment.substr(assignment.find('=') + 1);
}

// sets BUCKETDEM_DATA_DIR for one scope (nullptr: unset), then puts back what was there
class DataDirEnv {
 public:
  explicit DataDirEnv(const char* value) {
    if (const char* old = std::getenv("BUCKETDEM_DATA_DIR")) old_ = old;
    if (value) ::setenv("BUCKETDEM_DATA_DIR", value, 1);
    else ::unsetenv("BUCKETDEM_DATA_DIR");
  }
  ~DataDirEnv() {
    if (old_) ::setenv("BUCKETDEM_DATA_DIR", old_->c_str(), 1);
    else ::unsetenv("BUCKETDEM_DATA_DIR");
  }

 private:
  std::optional<std::string> old_;
};

}  // namespace

TEST(DataDir, ABinaryOutsideAnInstallTakesTheSourceTree) {
  const DataDirEnv unset(nullptr);
  EXPECT_EQ(scene::data_dir(), fs::path(BUCKETDEM_SOURCE_DIR));
  EXPECT_TRUE(fs::is_regular_file(scene::asset_dir() / "prototypes.yaml"));
}

TEST(DataDir, TheBucketGeometryEffectNamesMeshesInTheDataFolder) {
  const DataDirEnv unset(nullptr);
  EXPECT_EQ(mesh_of(0.0), scene::asset_dir() / "bucket.obj");
  EXPECT_EQ(mesh_of(1.0), scene::asset_dir() / "bucket_curved_teeth.obj");
  for (double value : {0.0, 1.0}) EXPECT_TRUE(fs::is_regular_file(mesh_of(value))) << mesh_of(value);
}

TEST(DataDir, TheEnvironmentOverridesIt) {
  const DataDirEnv elsewhere("/opt/elsewhere");
  EXPECT_EQ(scene::data_dir(), fs::path("/opt/elsewhere"));
  EXPECT_EQ(mesh_of(0.0), fs::path("/opt/elsewhere/assets/bucket.obj"));
}
