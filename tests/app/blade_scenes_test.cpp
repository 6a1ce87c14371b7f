// The blade check's shipped scenes (docs/validation.md, section 6) read as they should: the
// bed of scenes/blade/ is a level bed in a frictionless slice, the blades one plate across
// it with the tip at H - d, every depth on the same cached bed; the shear scenes read.
#include <gtest/gtest.h>

#include <string>

#include "app/run_settings.h"
#include "scene/config.h"
#include "scene/csv_trajectory.h"
#include "scene/shear_settings.h"

namespace {

const std::filesystem::path kSource(BUCKETDEM_SOURCE_DIR);

TEST(BladeScenes, EveryDepthCutsTheSameLevelBedWithOnePlate) {
  std::uint64_t bed_key = 0;
  for (const char* depth : {"006", "009", "012", "003"}) {
    const app::RunSettings r =
        app::read_run_settings(scene::Config::load(kSource / "scenes/blade" / (std::string("d") + depth + ".yaml")));
    EXPECT_EQ(r.pile.pile.mode, scene::PileMode::bed) << depth;
    EXPECT_TRUE(r.pile.bin.settings.frictionless_sides) << depth;
    ASSERT_EQ(r.bucket.body.parts.size(), 1u) << depth;
    if (bed_key == 0) bed_key = r.pile.key;
    EXPECT_EQ(r.pile.key, bed_key) << depth << ": another bed";
    ASSERT_TRUE(r.trajectory.csv_file) << depth;
    const scene::CsvTrajectory path = scene::CsvTrajectory::load(*r.trajectory.csv_file);
    EXPECT_NEAR(r.pile.pile.height_m - path.pose_at(0.0).z_m, std::stod(depth) / 100.0, 1e-9) << depth;
    EXPECT_NEAR(path.velocity_at(0.5).linear_m_s().x(), 0.05, 1e-9) << depth;
  }
}

TEST(BladeScenes, TheShearScenesRead) {
  EXPECT_EQ(scene::read_shear_settings(scene::Config::load(kSource / "scenes/shear/box.yaml")).kind,
            scene::ShearKind::box);
  EXPECT_EQ(scene::read_shear_settings(scene::Config::load(kSource / "scenes/shear/plate.yaml")).kind,
            scene::ShearKind::plate);
}

}  // namespace
