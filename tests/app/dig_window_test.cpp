// The dig window (render.camera: dig_window) from the series scenes' geometry: the pile
// box, the pile's height, the bucket and its start; and the series' Figure-10 settings.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/dig_window.h"
#include "app/run_settings.h"
#include "scene/config.h"
#include "scene/input_error.h"

namespace {

app::RunSettings settings_of(const std::string& scene, const std::vector<std::string>& overrides = {}) {
  return app::read_run_settings(scene::Config::load(BUCKETDEM_SOURCE_DIR "/scenes/" + scene, overrides));
}

// the shipped bucket's largest x-z extent (assets/bucket.obj, docs/bucket.md): from the top
// of the back plate (-0.166, 0.146) to the underside of the cutting edge (0, -0.006)
const double kBucketExtent_m = std::hypot(0.166, 0.152);

}  // namespace

TEST(DigWindow, SpansTheBucketsStartThePileBoxAndTheLiftedBucketAndFollowsThem) {
  const app::RunSettings s = settings_of("series/series-1.yaml");
  const scene::PlanarPose start{-0.45, 0.04, 0.0};
  const render::ViewWindow w = app::dig_window_m(s.pile.bin, s.pile.pile.height_m, s.bucket.hull, start);
  EXPECT_NEAR(w.x_min_m, -0.45 - 0.166, 1e-9);        // the back of the bucket's back plate
  EXPECT_NEAR(w.x_max_m, 0.40 + 0.02, 1e-9);          // the pile box's back plate, outer face
  EXPECT_NEAR(w.z_min_m, -0.02, 1e-9);                // the floor slab's underside
  EXPECT_NEAR(w.z_max_m, 0.23 + kBucketExtent_m, 1e-9);

  // the H = 0.31 m pile's window is 8 cm taller
  const app::RunSettings high = settings_of("series/series-9.yaml");
  const render::ViewWindow taller = app::dig_window_m(high.pile.bin, high.pile.pile.height_m, high.bucket.hull, start);
  EXPECT_NEAR(taller.z_max_m - w.z_max_m, 0.31 - 0.23, 1e-9);
  // a start 10 cm further back widens the window by 10 cm on the bucket's side only
  const render::ViewWindow wider = app::dig_window_m(s.pile.bin, s.pile.pile.height_m, s.bucket.hull, {-0.55, 0.04, 0.0});
  EXPECT_NEAR(wider.x_min_m - w.x_min_m, -0.10, 1e-9);
  EXPECT_EQ(wider.x_max_m, w.x_max_m);
  // a bucket starting above the lifted-bucket line (its floor at 0.60 m) still fits
  const render::ViewWindow high_start =
      app::dig_window_m(s.pile.bin, s.pile.pile.height_m, s.bucket.hull, {-0.45, 0.60, 0.0});
  EXPECT_NEAR(high_start.z_max_m, 0.60 + 0.146, 1e-9);
}

TEST(DigWindow, TheSeriesDrawFigureTenAtSixTimesInTheWindow) {
  for (const char* scene : {"series/series-1.yaml", "series/series-9.yaml"}) {
    const app::RunSettings s = settings_of(scene);
    EXPECT_EQ(s.render.view.camera, render::CameraPreset::window) << scene;
    EXPECT_EQ(s.render.snapshot_times_s, (std::vector<double>{0, 4.4, 8.8, 13.2, 17.6, 22})) << scene;
    ASSERT_TRUE(s.render.view.section_y_m) << scene;  // the section through the bucket's centre line
    EXPECT_EQ(*s.render.view.section_y_m, 0.0) << scene;
    EXPECT_TRUE(s.render.view.scale_bar) << scene;
    EXPECT_FALSE(s.render.view.window_m) << scene;  // set from the dig's start, not the scene alone
    const app::RenderOutputSettings framed = app::with_dig_window(s.render, s, {-0.45, 0.04, 0.0});
    ASSERT_TRUE(framed.view.window_m) << scene;
    EXPECT_NEAR(framed.view.window_m->x_max_m, 0.42, 1e-9) << scene;
  }
  // other cameras are left as they are
  const app::RunSettings side = settings_of("series/series-1.yaml", {"render.camera=side"});
  EXPECT_FALSE(app::with_dig_window(side.render, side, {-0.45, 0.04, 0.0}).view.window_m);
}

TEST(DigWindow, AMisspeltCameraIsRefusedNamingTheKey) {
  try {
    settings_of("series/series-1.yaml", {"render.camera=dig_windw"});
    FAIL() << "accepted render.camera=dig_windw";
  } catch (const scene::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("render.camera"), std::string::npos) << message;
    EXPECT_NE(message.find("dig_window"), std::string::npos) << message;
  }
}
