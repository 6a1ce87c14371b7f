// The `window` camera (a fixed rectangle of the side view, what render.camera: dig_window
// frames) and the scale bar: the golden of the cutaway window view with its twins (scale bar
// removed, frame moved 2 cm), the bar's length in world units, and a frame that does not
// move with what else the scene holds.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/annotations.h"
#include "render/camera.h"
#include "render/image_diff.h"
#include "render_test_support.h"
#include "test_scenes.h"

namespace {

// the small pile (x 0.05 to 0.47 m, 0.21 m high) and the bucket at its toe, in a bin from
// x = -0.27 to 0.57 m; the window leaves the bin's ends out, as the dig window does
const render::ViewWindow kWindow = {-0.30, 0.50, -0.01, 0.32};

render::RenderSettings window_settings() {
  render::RenderSettings s = render_test::small_settings();
  s.width_px = 480, s.height_px = 270;  // 16:9 like the runs' frames; a grain is some 14 px
  s.camera = render::CameraPreset::window;
  s.window_m = kWindow;
  s.section_y_m = 0.0;
  s.legend = false;
  return s;
}

render::Image render_window(const render::FrameScene& scene, const render::RenderSettings& settings) {
  return render_test::renderer().render(scene, settings);
}

render::ImageDiffResult against_golden(const render::FrameScene& scene, const render::RenderSettings& settings) {
  const render::FrameScene golden_scene = render_test::small_pile_scene();
  const render::Image golden = render_test::golden("window_scale_bar", render_window(golden_scene, window_settings()));
  return render::compare_images(golden, render_window(scene, settings));
}

bool is_ink(const render::Rgba8& p) { return p[0] < 60 && p[1] < 60 && p[2] < 60; }

// the longest run of ink pixels along one row of the image's top-left corner: the bar (the
// time stamp's strokes are a few px long)
int longest_ink_run_px(const render::Image& image) {
  int best = 0;
  for (int y = 0; y < image.height / 4; ++y)
    for (int x = 0, run = 0; x < image.width / 2; ++x) {
      run = is_ink(image.at(x, y)) ? run + 1 : 0;
      best = std::max(best, run);
    }
  return best;
}

}  // namespace

TEST(ScaleBar, IsARoundLengthWithinFifteenPercentOfTheView) {
  EXPECT_DOUBLE_EQ(render::scale_bar_length_m(1.0), 0.1);
  EXPECT_DOUBLE_EQ(render::scale_bar_length_m(0.93), 0.1);
  EXPECT_DOUBLE_EQ(render::scale_bar_length_m(0.5), 0.05);
  EXPECT_DOUBLE_EQ(render::scale_bar_length_m(0.3), 0.02);
  EXPECT_DOUBLE_EQ(render::scale_bar_length_m(2.2), 0.2);
  EXPECT_DOUBLE_EQ(render::scale_bar_length_m(4.0), 0.5);
  EXPECT_DOUBLE_EQ(render::scale_bar_length_m(0.0), 0.0);
  EXPECT_EQ(render::scale_bar_label(0.1), "0.1 m");
  EXPECT_EQ(render::scale_bar_label(0.05), "0.05 m");
  EXPECT_EQ(render::scale_bar_label(2.0), "2 m");
}

TEST(ScaleBar, IsItsLengthInTheWorldUnitsOfTheView) {
  const render::RenderSettings s = window_settings();
  const render::Image image = render_window(render_test::small_pile_scene(), s);
  // the window is 0.80 m wide, 16:9: the view is 0.80 m x 1.16 (margins) wide, 0.1 m of bar
  const double pixels_per_metre = s.height_px / ((kWindow.x_max_m - kWindow.x_min_m) / (16.0 / 9.0) * 1.16);
  EXPECT_NEAR(longest_ink_run_px(image), 0.1 * pixels_per_metre, 2.0);
  render::RenderSettings no_bar = s;
  no_bar.scale_bar = false;
  EXPECT_LT(longest_ink_run_px(render_window(render_test::small_pile_scene(), no_bar)), 10);
}

TEST(WindowView, GoldenMatches) {
  const auto r = against_golden(render_test::small_pile_scene(), window_settings());
  EXPECT_TRUE(r.passed) << render_test::describe(r);
}

TEST(WindowView, GoldenFailsWithoutTheScaleBar) {
  render::RenderSettings s = window_settings();
  s.scale_bar = false;
  const auto r = against_golden(render_test::small_pile_scene(), s);
  std::printf("scale bar removed: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

TEST(WindowView, GoldenFailsWhenTheFrameMovesTwoCentimetres) {
  render::RenderSettings s = window_settings();
  s.window_m->x_min_m += 0.02;
  s.window_m->x_max_m += 0.02;
  const auto r = against_golden(render_test::small_pile_scene(), s);
  std::printf("window moved 2 cm along x: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

// a grain far outside the window (as grains rolled to the bin's end are) moves the whole-bin
// side view's frame, not the window's
TEST(WindowView, FramesTheSameWhateverElseTheSceneHolds) {
  render::FrameScene far = render_test::small_pile_scene();
  far.particles.push_back({0, {1.5, 0.0, 0.02}, dem::Quat::Identity(), 0.03, 0.0});
  const auto r = against_golden(far, window_settings());
  EXPECT_TRUE(r.passed) << render_test::describe(r);
  render::RenderSettings side = window_settings();
  side.camera = render::CameraPreset::side;
  const render::Image near_side = render_window(render_test::small_pile_scene(), side);
  const auto moved = render::compare_images(near_side, render_window(far, side));
  EXPECT_FALSE(moved.passed) << render_test::describe(moved);
}

TEST(WindowView, WithoutAWindowIsTheSideView) {
  render::RenderSettings s = window_settings();
  s.window_m.reset();
  render::RenderSettings side = window_settings();
  side.camera = render::CameraPreset::side;
  const render::FrameScene scene = render_test::small_pile_scene();
  const auto r = render::compare_images(render_window(scene, side), render_window(scene, s));
  EXPECT_EQ(r.bad_pixels, 0) << render_test::describe(r);
}
