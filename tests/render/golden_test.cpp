// Golden images compared with the imgdiff metric at its default thresholds. Each golden
// has negative twins that must FAIL: bucket moved by 1 cm, one particle removed, a
// colour changed, the plot curve shifted. Regenerate with BUCKETDEM_UPDATE_GOLDEN=1
// (and look at the PNGs before committing them).
#include <gtest/gtest.h>

#include <functional>

#include "render/image_diff.h"
#include "render_test_support.h"
#include "test_scenes.h"

namespace {

struct Case {
  render::FrameScene scene;
  render::RenderSettings settings;
};

Case side_with_plot() {
  Case c{render_test::small_pile_scene(), render_test::small_settings()};
  c.settings.plot = render::PlotPlacement::bottom;
  return c;
}

Case three_quarter_by_height() {
  Case c{render_test::small_pile_scene(), render_test::small_settings()};
  c.settings.camera = render::CameraPreset::three_quarter;
  c.settings.colour_by = render::ColourBy::height;
  return c;
}

render::ImageDiffResult diff_against_golden(const std::string& name, const Case& golden_case,
                                            const std::function<void(Case&)>& change) {
  const render::Image golden = render_test::golden(name, render_test::renderer().render(golden_case.scene, golden_case.settings));
  Case changed = golden_case;
  change(changed);
  return render::compare_images(golden, render_test::renderer().render(changed.scene, changed.settings));
}

void move_bucket_1cm(Case& c) { c.scene.tools[0].pose.position_m.x() += 0.01; }
// a particle in the front row near the top: visible in both views
void remove_one_particle(Case& c) { c.scene.particles.erase(c.scene.particles.end() - 6); }
void recolour_bucket(Case& c) { c.scene.tools[0].colour = {0.80f, 0.45f, 0.10f}; }
void shift_vertical_force(Case& c) {
  for (auto& s : c.scene.simulated_forces) s.vertical_N += 10.0;
}

}  // namespace

TEST(Golden, SideViewWithPlotMatches) {
  const auto r = diff_against_golden("side_plot", side_with_plot(), [](Case&) {});
  EXPECT_TRUE(r.passed) << render_test::describe(r);
}

TEST(Golden, SideViewFailsWhenTheBucketMovesOneCentimetre) {
  const auto r = diff_against_golden("side_plot", side_with_plot(), move_bucket_1cm);
  std::printf("bucket +1 cm: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

TEST(Golden, SideViewFailsWithOneParticleRemoved) {
  const auto r = diff_against_golden("side_plot", side_with_plot(), remove_one_particle);
  std::printf("one particle removed: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

TEST(Golden, SideViewFailsWithTheBucketRecoloured) {
  const auto r = diff_against_golden("side_plot", side_with_plot(), recolour_bucket);
  std::printf("bucket recoloured: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

TEST(Golden, SideViewFailsWithThePlotCurveShifted) {
  const auto r = diff_against_golden("side_plot", side_with_plot(), shift_vertical_force);
  std::printf("vertical force +10 N: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

TEST(Golden, ThreeQuarterByHeightMatches) {
  const auto r = diff_against_golden("three_quarter_height", three_quarter_by_height(), [](Case&) {});
  EXPECT_TRUE(r.passed) << render_test::describe(r);
}

TEST(Golden, ThreeQuarterFailsWhenTheBucketMovesOneCentimetre) {
  const auto r = diff_against_golden("three_quarter_height", three_quarter_by_height(), move_bucket_1cm);
  std::printf("3/4 bucket +1 cm: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

TEST(Golden, ThreeQuarterFailsWithOneParticleRemoved) {
  const auto r = diff_against_golden("three_quarter_height", three_quarter_by_height(), remove_one_particle);
  std::printf("3/4 one particle removed: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}
