#include "scene/trajectory_settings.h"

#include <gtest/gtest.h>

#include <numbers>

#include "scene/input_error.h"
#include "temp_dir.h"

namespace {

TEST(TrajectorySettings, OperatorKeysWithDefaults) {
  const auto cfg = scene::Config::parse(
      "trajectory:\n"
      "  start: {z_m: 0.08}\n"
      "  operator:\n"
      "    force_limit_N: 150\n"
      "    rotate_rate_deg_s: 5\n"
      "    crowd_speed_m_s: 0.01\n",
      "s.yaml");
  const auto t = scene::read_trajectory_settings(cfg.section("trajectory"));
  EXPECT_EQ(t.kind, "operator");
  EXPECT_EQ(t.start.z_m, 0.08);
  EXPECT_EQ(t.operator_settings.force_limit_N, 150.0);
  EXPECT_NEAR(t.operator_settings.rotate_rate_rad_s, 5 * std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(t.operator_settings.push_speed_m_s, scene::OperatorSettings{}.push_speed_m_s);
  EXPECT_EQ(t.operator_settings.crowd_speed_m_s, 0.01);
  EXPECT_EQ(scene::OperatorSettings{}.crowd_speed_m_s, 0.0);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(TrajectorySettings, CsvKindNeedsAnExistingFile) {
  scene_test::TempDir dir;
  dir.write("dig.csv", "time_s,x_m,z_m,pitch_deg\n0,0,0,0\n");
  const auto good = dir.write("good.yaml", "trajectory: {kind: csv, file: dig.csv}\n");
  EXPECT_EQ(scene::read_trajectory_settings(scene::Config::load(good).section("trajectory")).csv_file,
            (dir.path() / "dig.csv").lexically_normal());
  const auto bad = dir.write("bad.yaml", "trajectory:\n  kind: csv\n  file: nope.csv\n");
  try {
    scene::read_trajectory_settings(scene::Config::load(bad).section("trajectory"));
    FAIL();
  } catch (const scene::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:3:9: trajectory.file: cannot find the file 'nope.csv'"),
              std::string::npos)
        << e.what();
  }
}

TEST(TrajectorySettings, ACsvSceneMayInheritAnOperatorSceneAndBeSwitchedBack) {
  // a csv scene extending an operator scene inherits start and operator, which it cannot
  // remove: they are checked but unused; switched back to operator, the inherited file is too
  scene_test::TempDir dir;
  dir.write("dig.csv", "time_s,x_m,z_m,pitch_deg\n0,0,0,0\n");
  dir.write("base.yaml", "trajectory:\n  start: {z_m: 0.04}\n  operator: {force_limit_N: 200}\n");
  const auto csv = dir.write("csv.yaml", "extends: base.yaml\ntrajectory: {kind: csv, file: dig.csv}\n");
  const scene::Config c = scene::Config::load(csv);
  EXPECT_EQ(scene::read_trajectory_settings(c.section("trajectory")).kind, "csv");
  EXPECT_NO_THROW(c.reject_unused());
  const std::vector<std::string> back{"trajectory.kind=operator"};
  const scene::Config o = scene::Config::load(csv, back);
  EXPECT_EQ(scene::read_trajectory_settings(o.section("trajectory")).kind, "operator");
  EXPECT_NO_THROW(o.reject_unused());
  // a misspelt inherited key is still an error in a csv scene
  dir.write("typo.yaml", "trajectory:\n  start: {z_m: 0.04}\n  operator: {force_limt_N: 200}\n");
  const auto bad = dir.write("bad.yaml", "extends: typo.yaml\ntrajectory: {kind: csv, file: dig.csv}\n");
  const scene::Config b = scene::Config::load(bad);
  scene::read_trajectory_settings(b.section("trajectory"));
  EXPECT_THROW(b.reject_unused(), scene::InputError);
}

TEST(TrajectorySettings, EveryKeyIsDocumented) {
  // docs/scene-format.md must list every key the reader asks for
  const auto cfg = scene::Config::parse("trajectory: {start: {z_m: 0.1}}\n", "s.yaml");
  scene::read_trajectory_settings(cfg.section("trajectory"));
  const std::string doc =
      scene_test::read_text(std::filesystem::path(BUCKETDEM_SOURCE_DIR) / "docs" / "scene-format.md");
  ASSERT_FALSE(doc.empty());
  auto keys = cfg.documented_keys();
  keys.push_back({"trajectory.file", "", "", "", "", "", true});
  for (const auto& k : keys)
    EXPECT_NE(doc.find("`" + k.path + "`"), std::string::npos) << k.path << " is not in docs/scene-format.md";
}

}  // namespace
