// The cutaway side view (RenderSettings::section_y_m) and the occlusion culling behind
// the frame time: what they must show, and what they must not change.
#include <gtest/gtest.h>

#include "render/image_diff.h"
#include "render/occlusion_cull.h"
#include "render_test_support.h"
#include "test_scenes.h"

namespace {

bool is_blue(const render::Rgba8& p) { return p[2] > p[0] + 40; }  // prototype 0 (cube) colour

// the bucket at the toe of the pile, a cube (prototype 0, blue) inside it at y = +0.05 m:
// behind the bucket's near side plate as the side view sees it
render::FrameScene pile_with_load() {
  render::FrameScene scene = render_test::small_pile_scene();
  scene.particles.push_back({0, {-0.17, 0.05, 0.04}, dem::Quat::Identity(), 0.05, 0.0});
  scene.particles.back().orientation = Eigen::AngleAxisd(0.3, dem::Vec3::UnitZ()) * dem::Quat::Identity();
  return scene;
}

render::RenderSettings section_settings() {
  render::RenderSettings s = render_test::small_settings();
  s.section_y_m = 0.0;
  s.legend = false;
  return s;
}

// pixels of the rendered image where the load cube is blue, whatever the framing
double blue_fraction(const render::Image& image) {
  return render_test::fraction_where(image, 0, 0, image.width, image.height, is_blue);
}

}  // namespace

TEST(SectionView, ShowsTheLoadTheBucketsNearSidePlateHides) {
  const render::FrameScene scene = pile_with_load();
  render::RenderSettings whole = section_settings();
  whole.section_y_m.reset();
  render::FrameScene without_cube = scene;
  without_cube.particles.pop_back();
  const render::Image cut = render_test::renderer().render(scene, section_settings());
  const render::Image cut_no_cube = render_test::renderer().render(without_cube, section_settings());
  const render::Image uncut = render_test::renderer().render(scene, whole);
  const render::Image uncut_no_cube = render_test::renderer().render(without_cube, whole);
  // the cube adds blue pixels only when the near side plate is cut away (its ~5 cm ≈ 30 px square)
  const double shown = blue_fraction(cut) - blue_fraction(cut_no_cube);
  const double hidden = blue_fraction(uncut) - blue_fraction(uncut_no_cube);
  EXPECT_GT(shown * cut.width * cut.height, 200.0);
  EXPECT_LT(std::abs(hidden) * uncut.width * uncut.height, 5.0);
}

TEST(SectionView, GoldenMatches) {
  const render::Image golden =
      render_test::golden("side_section", render_test::renderer().render(pile_with_load(), section_settings()));
  const auto r = render::compare_images(golden, render_test::renderer().render(pile_with_load(), section_settings()));
  EXPECT_TRUE(r.passed) << render_test::describe(r);
}

TEST(SectionView, GoldenFailsWhenThePlaneMovesOneRowOfGrains) {
  const render::Image golden =
      render_test::golden("side_section", render_test::renderer().render(pile_with_load(), section_settings()));
  render::RenderSettings moved = section_settings();
  moved.section_y_m = 0.01;  // the middle row of grains (y = 0) is cut away, the rear row shows
  const auto r = render::compare_images(golden, render_test::renderer().render(pile_with_load(), moved));
  std::printf("section plane y 0 -> 0.01 m: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

TEST(SectionView, GoldenFailsWithoutTheLoad) {
  const render::Image golden =
      render_test::golden("side_section", render_test::renderer().render(pile_with_load(), section_settings()));
  render::FrameScene scene = pile_with_load();
  scene.particles.pop_back();
  const auto r = render::compare_images(golden, render_test::renderer().render(scene, section_settings()));
  std::printf("load cube removed: %s\n", render_test::describe(r).c_str());
  EXPECT_FALSE(r.passed) << render_test::describe(r);
}

TEST(OcclusionCulling, HidesOnlyWhatIsBehindAWall) {
  const auto prototypes = render_test::six_prototypes();
  // a 5 x 5 wall of 4 cm cubes at y = 0, seen from -y; one cube behind it, one in front
  std::vector<render::ParticleInstance> particles;
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 5; ++k) particles.push_back({0, {0.04 * (i - 2), 0.0, 0.04 * (k - 2)}, dem::Quat::Identity(), 0.041, 0.0});
  particles.push_back({0, {0.0, 0.1, 0.0}, dem::Quat::Identity(), 0.04, 0.0});    // behind the centre
  particles.push_back({0, {0.0, -0.1, 0.0}, dem::Quat::Identity(), 0.04, 0.0});   // in front
  particles.push_back({0, {0.11, 0.1, 0.0}, dem::Quat::Identity(), 0.04, 0.0});   // behind, sticking out
  std::vector<const render::ParticleInstance*> pointers;
  for (const auto& p : particles) pointers.push_back(&p);
  const render::Mat4f view =
      render::orthographic(-0.2, 0.2, -0.15, 0.15, 0.1, 3.0) * render::look_at({0, -1, 0}, {0, 0, 0}, {0, 0, 1});
  const std::vector<char> hidden = render::hidden_particles(prototypes, pointers, view, 400, 300);
  EXPECT_EQ(hidden[25], 1);  // behind
  EXPECT_EQ(hidden[26], 0);  // in front
  EXPECT_EQ(hidden[27], 0);  // sticks out past the wall's edge
  for (int i = 0; i < 25; ++i) EXPECT_EQ(hidden[std::size_t(i)], 0) << i;  // the wall itself is seen
  // a perspective view culls nothing
  const render::Mat4f perspective =
      render::perspective(30, 4.0 / 3.0, 0.1, 3.0) * render::look_at({0, -1, 0}, {0, 0, 0}, {0, 0, 1});
  const std::vector<char> none = render::hidden_particles(prototypes, pointers, perspective, 400, 300);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
}

TEST(OcclusionCulling, ChangesNoPixelOfALargePile) {
  render::FrameScene scene = render_test::large_pile_scene(6000);
  for (render::CameraPreset camera : {render::CameraPreset::side, render::CameraPreset::follow_tool}) {
    render::RenderSettings s;
    s.width_px = 640, s.height_px = 360;
    s.camera = camera;
    s.shadow_map_px = 1024;
    s.colour_by = render::ColourBy::palette;
    const render::Image culled = render_test::renderer().render(scene, s);
    s.occlusion_culling = false;
    const render::Image all = render_test::renderer().render(scene, s);
    long differing = 0;
    for (std::size_t i = 0; i < all.rgba.size(); i += 4)
      differing += (all.rgba[i] != culled.rgba[i] || all.rgba[i + 1] != culled.rgba[i + 1] ||
                    all.rgba[i + 2] != culled.rgba[i + 2]);
    std::printf("camera %d: %ld of %d pixels differ with culling\n", int(camera), differing, all.width * all.height);
    const auto r = render::compare_images(all, culled);
    EXPECT_TRUE(r.passed) << render_test::describe(r);
    EXPECT_LT(differing, 20);
  }
}
