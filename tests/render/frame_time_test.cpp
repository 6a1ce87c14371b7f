// Not a test but a measurement (never fails on time): a 1280 x 720 frame of a
// ~17 000-particle pile with the force plot. Run by hand:
//   render_tests --gtest_also_run_disabled_tests --gtest_filter=FrameTime.*
// It also writes docs-ready images to $BUCKETDEM_RENDER_SAMPLES_DIR when that is set.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <optional>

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
  struct Variant {
    const char* name;
    bool shadows;
    int shadow_map_px, msaa;
    std::optional<double> section_y_m;
    bool culling = true;
  };
  const Variant variants[] = {{"shadows 2048, MSAA 4, no occlusion culling", true, 2048, 4, {}, false},
                              {"no shadows,   MSAA 4, no occlusion culling", false, 2048, 4, {}, false},
                              {"shadows 2048, MSAA 4", true, 2048, 4, {}},
                              {"shadows 1024, MSAA 4", true, 1024, 4, {}},
                              {"no shadows,   MSAA 4", false, 2048, 4, {}},
                              {"shadows 2048, MSAA 1", true, 2048, 1, {}},
                              {"shadows 2048, MSAA 4, section y = 0", true, 2048, 4, 0.0},
                              {"shadows 1024, MSAA 4, section y = 0", true, 1024, 4, 0.0}};
  for (const Variant& v : variants) {
    s.shadows = v.shadows;
    s.shadow_map_px = v.shadow_map_px;
    s.msaa_samples = v.msaa;
    s.section_y_m = v.section_y_m;
    s.occlusion_culling = v.culling;
    render_test::renderer().render(scene, s);  // warm-up of this variant (framebuffer sizes)
    const int frames = 5;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
      scene.time_s = 8.8 + 0.033 * i;
      render_test::renderer().render(scene, s);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
    std::printf("%zu particles, 1280 x 720, plot, %s: %.1f ms/frame\n", scene.particles.size(), v.name, ms);
  }
  s = render::RenderSettings{};
  s.plot = render::PlotPlacement::bottom;
  s.colour_by = render::ColourBy::palette;
  s.section_y_m = 0.0;  // what runs draw: the cutaway at the bucket's centre line
  if (const char* dir = std::getenv("BUCKETDEM_RENDER_SAMPLES_DIR")) {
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
