// Not a test but a measurement (never fails on time): a 1280 x 720 frame of a
// ~17 000-particle pile with the force plot. Run by hand:
//   render_tests --gtest_also_run_disabled_tests --gtest_filter=FrameTime.*
// It also writes docs-ready images to $BUCKETDEM_RENDER_SAMPLES_DIR when that is set.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>

#include "render/montage.h"
#include "render/png_io.h"
#include "render_test_support.h"
#include "test_scenes.h"

TEST(FrameTime, DISABLED_Pile17000At1280x720WithPlot) {
  render::FrameScene scene = render_test::large_pile_scene(17000);
  render::RenderSettings s;
  s.plot = render::PlotPlacement::bottom;
  s.colour_by = render::ColourBy::palette;
  render_test::renderer().render(scene, s);  // warm-up: buffers, shaders, glyph atlases
  for (const auto& [shadows, msaa] : {std::pair{true, 4}, std::pair{false, 4}, std::pair{true, 1}, std::pair{false, 1}}) {
    s.shadows = shadows;
    s.msaa_samples = msaa;
    const int frames = 5;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
      scene.time_s = 8.8 + 0.033 * i;
      render_test::renderer().render(scene, s);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
    std::printf("%zu particles, 1280 x 720, plot, shadows %s, MSAA %d: %.1f ms/frame\n", scene.particles.size(),
                shadows ? "on" : "off", s.msaa_samples, ms);
  }
  if (const char* dir = std::getenv("BUCKETDEM_RENDER_SAMPLES_DIR")) {
    s.shadows = true;
    s.msaa_samples = 4;
    render::write_png(render_test::renderer().render(scene, s), std::string(dir) + "/render_snapshot.png");
    std::vector<render::Image> panels;
    render::RenderSettings panel = s;
    panel.width_px = 480, panel.height_px = 270, panel.plot = render::PlotPlacement::none, panel.legend = false;
    for (int i = 0; i < 6; ++i) {
      scene.time_s = 4.4 * i;
      scene.tools[0].pose.position_m.x() = 1.05 - 0.05 * i;
      panels.push_back(render_test::renderer().render(scene, panel));
    }
    render::write_png(render::montage(panels, {.columns = 2}), std::string(dir) + "/render_montage.png");
  }
}
