// Small scenes with known geometry, checked by pixel statistics (no golden files):
// the bucket's silhouette covers the pixels its mesh projects to; colours land where
// the particles are.
#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render_test_support.h"
#include "test_scenes.h"

namespace {

// orthographic side view, 600 px per metre: world (x, z) -> pixel (160 + 600 x, 120 - 600 (z - 0.08))
render::RenderSettings known_side_view() {
  render::RenderSettings s = render_test::small_settings();
  s.camera = render::CameraPreset::free;
  s.free_camera.orthographic = true;
  s.free_camera.ortho_height_m = 0.4;
  s.free_camera.target_m = {0.0, 0.0, 0.08};
  s.free_camera.eye_m = {0.0, -1.0, 0.08};
  s.time_stamp = s.scale_bar = s.legend = false;
  return s;
}

bool is_background(const render::Rgba8& p) { return p[0] > 235 && p[1] > 235 && p[2] > 235; }

}  // namespace

TEST(ImageStatistics, BucketSilhouetteCoversItsProjectedPixels) {
  render::FrameScene scene;
  scene.floor_height_m = -1.0;  // out of view
  scene.tools.push_back({render_test::bucket_obj_path(), {}, {0.80f, 0.62f, 0.10f}});
  const render::Image image = render_test::renderer().render(scene, known_side_view());
  // the side plate spans x in [-0.145, 0] m, z in [0, 0.16] m -> pixels x [73, 160), y [72, 168)
  EXPECT_EQ(render_test::fraction_where(image, 75, 74, 158, 166, [](auto p) { return !is_background(p); }), 1.0);
  // yellow but for the back plate's 5 mm edge (dark, 2-3 px at the left)
  EXPECT_GT(render_test::fraction_where(image, 75, 74, 158, 166, [](auto p) { return p[0] > p[2] + 60; }), 0.97);
  const double left = render_test::fraction_where(image, 0, 0, 71, 240, [](auto p) { return !is_background(p); });
  const double right = render_test::fraction_where(image, 162, 0, 320, 240, [](auto p) { return !is_background(p); });
  const double above = render_test::fraction_where(image, 0, 0, 320, 70, [](auto p) { return !is_background(p); });
  const double below = render_test::fraction_where(image, 0, 170, 320, 240, [](auto p) { return !is_background(p); });
  EXPECT_EQ(left, 0.0);
  EXPECT_EQ(right, 0.0);
  EXPECT_EQ(above, 0.0);
  EXPECT_EQ(below, 0.0);
}

TEST(ImageStatistics, ShapeColourLandsOnTheParticle) {
  render::FrameScene scene;
  scene.floor_height_m = -1.0;
  scene.prototypes = render_test::six_prototypes();
  // a cube (prototype 0: blue) at x = 0.1 m and an octahedron (5: grey) at x = -0.1 m, both at z = 0.08 m
  scene.particles.push_back({0, {0.1, 0.0, 0.08}, dem::Quat::Identity(), 0.05, 0.0});
  scene.particles.push_back({5, {-0.1, 0.0, 0.08}, dem::Quat::Identity(), 0.05, 0.0});
  render::RenderSettings s = known_side_view();
  s.colour_by = render::ColourBy::shape;
  const render::Image image = render_test::renderer().render(scene, s);
  // cube centre at pixel (220, 120), octahedron at (100, 120)
  EXPECT_GT(render_test::fraction_where(image, 212, 112, 228, 128, [](auto p) { return p[2] > p[0] + 40; }), 0.99);
  EXPECT_GT(render_test::fraction_where(image, 96, 116, 104, 124, [](auto p) {
              return std::abs(p[0] - p[2]) < 12 && !is_background(p);
            }), 0.99);
  EXPECT_EQ(render_test::fraction_where(image, 0, 0, 320, 80, [](auto p) { return !is_background(p); }), 0.0);
}

TEST(ImageStatistics, HeightColourGoesFromDarkBlueLowToYellowHigh) {
  render::FrameScene scene;
  scene.floor_height_m = -1.0;
  scene.prototypes = render_test::six_prototypes();
  scene.particles.push_back({0, {-0.1, 0.0, 0.0}, dem::Quat::Identity(), 0.05, 0.0});
  scene.particles.push_back({0, {0.1, 0.0, 0.16}, dem::Quat::Identity(), 0.05, 0.0});
  render::RenderSettings s = known_side_view();
  s.colour_by = render::ColourBy::height;
  s.colour_range = std::array<double, 2>{0.0, 0.16};
  const render::Image image = render_test::renderer().render(scene, s);
  // low one at pixel (100, 168): viridis' dark purple end; high one at (220, 72): yellow end
  EXPECT_GT(render_test::fraction_where(image, 94, 162, 106, 174, [](auto p) { return p[2] > p[1] + 20; }), 0.99);
  EXPECT_GT(render_test::fraction_where(image, 214, 66, 226, 78, [](auto p) { return p[0] > p[2] + 60; }), 0.99);
}

TEST(ImageStatistics, OverlaysStayInTheirCorners) {
  render::FrameScene scene = render_test::small_pile_scene();
  render::RenderSettings s = render_test::small_settings();
  s.plot = render::PlotPlacement::bottom;
  const render::Image image = render_test::renderer().render(scene, s);
  // time stamp text (dark) top left; plot area below 68% of the height is mostly white paper
  EXPECT_GT(render_test::fraction_where(image, 0, 0, 80, 22, [](auto p) { return p[0] < 100; }), 0.02);
  const double plot_white = render_test::fraction_where(image, 0, 170, 320, 240, [](auto p) {
    return p[0] == 255 && p[1] == 255 && p[2] == 255;
  });
  EXPECT_GT(plot_white, 0.6);
  EXPECT_LT(plot_white, 0.98);  // but it has curves, ticks and text
}
