// The imgdiff metric on changes that must pass (rasterisation jitter) and changes that
// must fail (real regressions). The numbers printed here are the measurements quoted in
// docs/rendering.md to justify the default thresholds.
#include <gtest/gtest.h>

#include "render/camera.h"
#include "render/image_diff.h"
#include "render_test_support.h"
#include "test_scenes.h"

namespace {

render::Image rect_image(int w, int h, int x0, int y0, int x1, int y1, render::Rgba8 colour) {
  render::Image image(w, h, {250, 250, 250, 255});
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 4; ++c) image.pixel(x, y)[c] = colour[c];
  return image;
}

// the small side view with a free orthographic camera, shifted by (dx, dy) pixels
render::RenderSettings side_shifted(double dx_px, double dy_px) {
  render::RenderSettings s = render_test::small_settings();
  s.plot = render::PlotPlacement::bottom;
  s.camera = render::CameraPreset::free;
  s.free_camera.orthographic = true;
  s.free_camera.ortho_height_m = 0.36;
  const double metres_per_px = s.free_camera.ortho_height_m / (s.height_px * (1.0 - s.plot_fraction));
  s.free_camera.target_m = {0.2 + dx_px * metres_per_px, 0.0, 0.12 + dy_px * metres_per_px};
  s.free_camera.eye_m = s.free_camera.target_m + dem::Vec3(0.0, -1.5, 0.05);  // 2 degrees down, like the preset
  return s;
}

}  // namespace

TEST(ImageDiff, IdenticalImagesPass) {
  const render::Image a = rect_image(64, 48, 10, 10, 30, 30, {200, 30, 30, 255});
  const auto r = render::compare_images(a, a);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.bad_pixels, 0);
}

TEST(ImageDiff, OnePixelShiftOfAnEdgePasses) {
  const auto r = render::compare_images(rect_image(64, 48, 10, 10, 30, 30, {200, 30, 30, 255}),
                                        rect_image(64, 48, 11, 10, 31, 31, {200, 30, 30, 255}));
  EXPECT_TRUE(r.passed) << render_test::describe(r);
  EXPECT_EQ(r.bad_pixels, 0);
}

TEST(ImageDiff, MissingOnePixelLineFails) {
  render::Image a = rect_image(64, 48, 0, 0, 0, 0, {0, 0, 0, 255});
  const render::Image b = a;
  for (int x = 5; x < 45; ++x) a.pixel(x, 20)[0] = a.pixel(x, 20)[1] = 40;  // a thin dark line
  const auto r = render::compare_images(a, b);
  EXPECT_FALSE(r.passed) << render_test::describe(r);
  EXPECT_EQ(r.largest_blob_px, 40);
}

TEST(ImageDiff, DifferentSizesFail) {
  EXPECT_FALSE(render::compare_images(render::Image(4, 4), render::Image(4, 5)).passed);
}

TEST(ImageDiff, HeatMapMarksBadPixelsRed) {
  const auto r = render::compare_images(rect_image(32, 32, 4, 4, 20, 20, {0, 0, 200, 255}),
                                        rect_image(32, 32, 4, 4, 20, 20, {200, 200, 0, 255}));
  EXPECT_EQ(r.heat_map.at(10, 10), (render::Rgba8{230, 0, 0, 255}));
  EXPECT_NE(r.heat_map.at(28, 28), (render::Rgba8{230, 0, 0, 255}));
}

// Jitter that a different Mesa / driver could plausibly introduce must pass
TEST(ImageDiffCalibration, SubPixelCameraJitterPasses) {
  const render::FrameScene scene = render_test::small_pile_scene();
  const render::Image reference = render_test::renderer().render(scene, side_shifted(0.0, 0.0));
  for (const auto& [dx, dy] : {std::pair{0.5, 0.0}, std::pair{0.0, 0.5}, std::pair{0.5, 0.5}, std::pair{-0.5, 0.25}}) {
    const auto r = render::compare_images(reference, render_test::renderer().render(scene, side_shifted(dx, dy)));
    std::printf("camera jitter (%.2f, %.2f) px: %s\n", dx, dy, render_test::describe(r).c_str());
    EXPECT_TRUE(r.passed) << render_test::describe(r);
  }
}

TEST(ImageDiffCalibration, TinyPoseNoisePasses) {
  // 0.02 mm and 1e-4 rad: far below a pixel (0.36 m / 163 px = 2.2 mm per pixel)
  const render::FrameScene scene = render_test::small_pile_scene();
  render::FrameScene noisy = scene;
  for (std::size_t i = 0; i < noisy.particles.size(); ++i) {
    const double e = (int(i * 7919 % 11) - 5) * 4e-6;
    noisy.particles[i].position_m += dem::Vec3(e, -e, e);
    noisy.particles[i].orientation = noisy.particles[i].orientation * Eigen::AngleAxisd(e * 25.0, dem::Vec3::UnitX());
  }
  const auto r = render::compare_images(render_test::renderer().render(scene, side_shifted(0, 0)),
                                        render_test::renderer().render(noisy, side_shifted(0, 0)));
  std::printf("pose noise 0.02 mm: %s\n", render_test::describe(r).c_str());
  EXPECT_TRUE(r.passed) << render_test::describe(r);
}

TEST(ImageDiffCalibration, ShadowMapResolutionChangePasses) {
  // a stand-in for a driver that filters or quantises the depth map differently
  const render::FrameScene scene = render_test::small_pile_scene();
  render::RenderSettings other = side_shifted(0, 0);
  other.shadow_map_px = 1536;
  const auto r = render::compare_images(render_test::renderer().render(scene, side_shifted(0, 0)),
                                        render_test::renderer().render(scene, other));
  std::printf("shadow map 1024 -> 1536 px: %s\n", render_test::describe(r).c_str());
  EXPECT_TRUE(r.passed) << render_test::describe(r);
}

// A plot line that vanishes must fail
TEST(ImageDiffCalibration, MissingMeasuredCurveFails) {
  const render::FrameScene scene = render_test::small_pile_scene();
  render::FrameScene without = scene;
  without.measured_forces.erase(without.measured_forces.begin() + 60, without.measured_forces.end());
  const auto r = render::compare_images(render_test::renderer().render(scene, side_shifted(0, 0)),
                                        render_test::renderer().render(without, side_shifted(0, 0)));
  std::printf("measured curves cut at 6 s: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}
