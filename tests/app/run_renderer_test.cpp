// RunRenderer driven over simulated time without stepping the physics: a small hand-built
// Model/State (real prototypes, the real bucket mesh), the bucket moved by hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "app/frame_of_state.h"
#include "app/run_renderer.h"
#include "dem/particles.h"
#include "render/png_io.h"
#include "render/video_probe.h"
#include "scene/bin_settings.h"
#include "scene/config.h"
#include "scene/input_error.h"
#include "scene/prototype_library.h"
#include "scene/tool_mesh.h"

namespace {

const std::filesystem::path kBucketMesh = BUCKETDEM_SOURCE_DIR "/assets/bucket.obj";

struct Scene {
  dem::Model model;
  dem::State state;
  int bucket = -1, gate = -1;
};

// a 0.6 m wide bin (floor, two side plates), a gate (inactive), the bucket, a small heap
Scene small_scene() {
  Scene s;
  s.model.shapes = scene::load_prototype_library(BUCKETDEM_SOURCE_DIR "/assets/prototypes.yaml");
  dem::KinematicBody bin{"bin", {}};
  bin.parts.push_back({"floor", scene::box_slab({-0.6, -0.32, -0.02}, {0.6, 0.32, 0.0}), 1});
  bin.parts.push_back({"side-", scene::box_slab({-0.6, -0.32, 0.0}, {0.6, -0.30, 0.3}), 1});
  bin.parts.push_back({"side+", scene::box_slab({-0.6, 0.30, 0.0}, {0.6, 0.32, 0.3}), 1});
  s.model.bodies.push_back(bin);
  s.model.bodies.push_back({"gate", {{"gate", scene::box_slab({0.0, -0.3, 0.0}, {0.02, 0.3, 0.3}), 1}}});
  s.gate = 1;
  dem::KinematicBody bucket{"bucket", {}};
  for (const scene::ToolPart& p : scene::load_tool_mesh(kBucketMesh)) bucket.parts.push_back({p.name, p.shape, 1});
  s.model.bodies.push_back(bucket);
  s.bucket = 2;
  dem::init_bodies(s.model, s.state);
  s.state.bodies[std::size_t(s.gate)].active = false;
  s.state.bodies[std::size_t(s.bucket)].pose.position_m = {-0.35, 0.0, 0.0};
  // a heap section across the whole bin width: rows of 40 mm particles, narrower upwards
  int k = 0;
  for (int row = 0; row < 5; ++row)
    for (int i = 0; i < 12 - 2 * row; ++i)
      for (int j = 0; j < 13; ++j, ++k)
        dem::add_particle(s.model, s.state, k % int(s.model.shapes.size()), 0.03,
                          {{0.05 + 0.045 * (i + row), -0.27 + 0.045 * j, 0.025 + 0.04 * row},
                           dem::Quat(Eigen::AngleAxisd(0.7 * k, dem::Vec3(1, 2, 3).normalized()))});
  return s;
}

app::RenderOutputSettings small_settings() {
  app::RenderOutputSettings s;
  s.view.width_px = 320, s.view.height_px = 240;
  s.view.shadow_map_px = 512;
  s.video_fps = 10;
  s.snapshot_times_s = {0.0, 0.4, 0.8};
  return s;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bucketdem_app_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

// the dig of one simulated second in steps of 10 ms; first contact at stage time 0.2 s.
// The renderer sees steps first_step to last_step, and the forces recorded since step 1.
void drive(app::RunRenderer& renderer, Scene& s, int first_step, int last_step) {
  std::vector<render::ForceSample> forces;
  for (int k = 1; k <= last_step; ++k) {
    const double t = 0.01 * k, plot_t = t - 0.2;
    s.state.bodies[std::size_t(s.bucket)].pose.position_m.x() = -0.35 + 0.3 * t;
    s.state.time_s = t;
    forces.push_back({plot_t, 100.0 * std::max(0.0, plot_t), 50.0 * std::max(0.0, plot_t)});
    if (k >= first_step) renderer.after_step(s.model, s.state, t, plot_t, forces);
  }
}

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(FrameOfState, DrawsTheBucketFromItsMeshAndLeavesOutInactiveBodies) {
  const Scene s = small_scene();
  const render::FrameScene with_mesh = app::frame_of_state(s.model, s.state, {kBucketMesh, -1});
  ASSERT_EQ(with_mesh.tools.size(), 1u);
  EXPECT_EQ(with_mesh.tools[0].mesh_path, kBucketMesh.string());
  EXPECT_DOUBLE_EQ(with_mesh.tools[0].pose.position_m.x(), -0.35);
  EXPECT_EQ(with_mesh.bin_plates.size(), 2u);  // the side plates: floor drawn as floor, gate inactive, bucket a mesh
  EXPECT_EQ(with_mesh.particles.size(), s.state.particles.size());

  const render::FrameScene without_mesh = app::frame_of_state(s.model, s.state);
  EXPECT_TRUE(without_mesh.tools.empty());
  EXPECT_EQ(without_mesh.bin_plates.size(), 2u + 5u);  // the bucket's five plates as boxes

  Scene active_gate = small_scene();
  active_gate.state.bodies[std::size_t(active_gate.gate)].active = true;
  EXPECT_EQ(app::frame_of_state(active_gate.model, active_gate.state, {kBucketMesh, 2}).bin_plates.size(), 3u);
  EXPECT_THROW(app::frame_of_state(s.model, s.state, {kBucketMesh, 7}), std::invalid_argument);
}

TEST(RunRenderer, WritesOneFramePerTenthSecondSnapshotsAndMontage) {
  Scene s = small_scene();
  const auto dir = fresh_dir("dig");
  {
    app::RunRenderer renderer(small_settings(), dir, "dig", kBucketMesh, s.bucket);
    drive(renderer, s, 1, 100);
    renderer.finish();
    EXPECT_GT(renderer.wall_seconds(), 0.0);
    EXPECT_EQ(renderer.video_path(), dir / "dig.mp4");
    // frames at stage time 0, 0.1, ..., 1.0
    EXPECT_EQ(renderer.video_frames(), 11);
  }
  const render::VideoProbe video = render::probe_video((dir / "dig.mp4").string());
  EXPECT_EQ(video.frames, 11);
  EXPECT_EQ(video.width_px, 320);
  EXPECT_EQ(video.height_px, 240);
  EXPECT_NEAR(video.fps, 10.0, 1e-9);

  for (const char* name : {"dig-T00.0s.png", "dig-T00.4s.png", "dig-T00.8s.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "images" / name)) << name;
  const render::Image t04 = render::read_png((dir / "images/dig-T00.4s.png").string());
  const render::Image t08 = render::read_png((dir / "images/dig-T00.8s.png").string());
  EXPECT_EQ(t04.width, 320);
  EXPECT_NE(t04.rgba, t08.rgba);  // the bucket moved 12 cm
  const render::Image montage = render::read_png((dir / "images/montage.png").string());
  EXPECT_EQ(montage.width, 2 * 320 + 3 * 6);   // two columns, gaps around
  EXPECT_EQ(montage.height, 2 * 240 + 3 * 6);  // three panels: two rows
}

TEST(RunRenderer, NothingDueMeansNoRenderingAndNoFiles) {
  Scene s = small_scene();
  const auto dir = fresh_dir("idle");
  app::RenderOutputSettings settings = small_settings();
  settings.dig_video = false;
  settings.snapshot_times_s = {5.0};
  app::RunRenderer renderer(settings, dir, "dig", kBucketMesh, s.bucket);
  drive(renderer, s, 1, 100);
  EXPECT_EQ(renderer.wall_seconds(), 0.0);  // not even a clock read happened
  renderer.finish();
  EXPECT_FALSE(std::filesystem::exists(dir));

  app::RenderOutputSettings off = small_settings();
  off.enabled = false;
  app::RunRenderer disabled(off, dir, "dig", kBucketMesh, s.bucket);
  drive(disabled, s, 1, 100);
  disabled.finish();
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(RunRenderer, ResumedRunEndsWithTheUninterruptedVideoAndKeepsEarlierSnapshots) {
  Scene s = small_scene();
  const auto whole_dir = fresh_dir("resume-whole");
  {
    app::RunRenderer whole(small_settings(), whole_dir, "dig", kBucketMesh, s.bucket);
    drive(whole, s, 1, 100);
    whole.finish();
  }
  const auto dir = fresh_dir("resume");
  {
    app::RunRenderer first(small_settings(), dir, "dig", kBucketMesh, s.bucket);
    drive(first, s, 1, 55);
    first.checkpoint_taken();  // after step 55 (0.55 s)
    drive(first, s, 56, 95);   // killed at 0.95 s, past a segment closed: no finish()
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "dig.mp4"));
  EXPECT_TRUE(std::filesystem::exists(dir / ".video/dig-0000.mp4"));  // frames 0 ... 0.9 s
  const auto t00 = std::filesystem::last_write_time(dir / "images/dig-T00.0s.png");
  app::RunRenderer resumed(small_settings(), dir, "dig", kBucketMesh, s.bucket);
  resumed.resume_after(0.01 * 55, 0.01 * 55 - 0.2);
  drive(resumed, s, 56, 100);
  resumed.finish();
  EXPECT_EQ(resumed.video_path(), dir / "dig.mp4");
  EXPECT_EQ(resumed.video_frames(), 11);
  EXPECT_EQ(render::probe_video((dir / "dig.mp4").string()).frames, 11);
  EXPECT_EQ(bytes_of(dir / "dig.mp4"), bytes_of(whole_dir / "dig.mp4"));
  EXPECT_FALSE(std::filesystem::exists(dir / ".video"));
  EXPECT_EQ(std::filesystem::last_write_time(dir / "images/dig-T00.0s.png"), t00);  // not retaken
  EXPECT_TRUE(std::filesystem::exists(dir / "images/dig-T00.8s.png"));
  EXPECT_EQ(render::read_png((dir / "images/montage.png").string()).height, 2 * 240 + 3 * 6);  // all three panels
}

TEST(RunRenderer, ResumedRunWithoutItsVideoFramesStartsTheVideoAtTheResume) {
  Scene s = small_scene();
  const auto dir = fresh_dir("resume-lost");
  {
    app::RunRenderer first(small_settings(), dir, "dig", kBucketMesh, s.bucket);
    drive(first, s, 1, 55);
  }
  std::filesystem::remove_all(dir / ".video");
  app::RunRenderer resumed(small_settings(), dir, "dig", kBucketMesh, s.bucket);
  resumed.resume_after(0.01 * 55, 0.01 * 55 - 0.2);
  drive(resumed, s, 56, 100);
  resumed.finish();
  EXPECT_EQ(render::probe_video((dir / "dig.mp4").string()).frames, 5);  // 0.6 ... 1.0
}

TEST(RunRenderer, RunResumedAtItsEndStillJoinsItsVideo) {
  Scene s = small_scene();
  const auto dir = fresh_dir("resume-end");
  {
    app::RunRenderer first(small_settings(), dir, "dig", kBucketMesh, s.bucket);
    drive(first, s, 1, 100);  // checkpoint after the last step, killed before finish()
  }
  app::RunRenderer resumed(small_settings(), dir, "dig", kBucketMesh, s.bucket);
  resumed.resume_after(0.01 * 100, 0.01 * 100 - 0.2);
  resumed.finish();
  EXPECT_EQ(render::probe_video((dir / "dig.mp4").string()).frames, 11);
}

TEST(RunRenderer, PileStageWritesOnlyItsVideoWhenAsked) {
  Scene s = small_scene();
  const auto dir = fresh_dir("pile");
  app::RenderOutputSettings settings = small_settings();
  settings.pile_video = true;
  app::RunRenderer renderer(settings, dir, "pile", {}, -1);
  for (int k = 1; k <= 30; ++k) renderer.after_step(s.model, s.state, 0.01 * k, 0.01 * k, {});
  renderer.finish();
  EXPECT_EQ(render::probe_video((dir / "pile.mp4").string()).frames, 4);  // 0, 0.1, 0.2, 0.3
  EXPECT_FALSE(std::filesystem::exists(dir / "images"));                 // snapshots belong to the dig

  // the pile's generation resumed from its partial checkpoint (at 0.17 s; killed at 0.23 s)
  const auto resumed_dir = fresh_dir("pile-resumed");
  {
    app::RunRenderer first(settings, resumed_dir, "pile", {}, -1);
    for (int k = 1; k <= 23; ++k) first.after_step(s.model, s.state, 0.01 * k, 0.01 * k, {});
  }
  app::RunRenderer resumed(settings, resumed_dir, "pile", {}, -1);
  resumed.resume_after(0.01 * 17, 0.01 * 17);
  for (int k = 18; k <= 30; ++k) resumed.after_step(s.model, s.state, 0.01 * k, 0.01 * k, {});
  resumed.finish();
  EXPECT_EQ(bytes_of(resumed_dir / "pile.mp4"), bytes_of(dir / "pile.mp4"));
}

TEST(RenderOutputSettings, ReadsKeysAndRejectsBadOnes) {
  const scene::Config cfg = scene::Config::parse(
      "render:\n  width_px: 640\n  camera: three_quarter\n  colour_by: height\n  section: false\n"
      "  video_fps: 30\n  snapshot_times_s: [1, 2.5]\n  pile_video: true\n",
      "test.yaml");
  const app::RenderOutputSettings s = app::read_render_output_settings(cfg.section("render"));
  EXPECT_EQ(s.view.width_px, 640);
  EXPECT_EQ(s.view.height_px, 720);
  EXPECT_EQ(s.view.camera, render::CameraPreset::three_quarter);
  EXPECT_EQ(s.view.colour_by, render::ColourBy::height);
  EXPECT_FALSE(s.view.section_y_m.has_value());
  EXPECT_EQ(s.view.plot, render::PlotPlacement::bottom);
  EXPECT_EQ(s.video_fps, 30);
  EXPECT_EQ(s.snapshot_times_s, (std::vector<double>{1, 2.5}));
  EXPECT_TRUE(s.pile_video);
  EXPECT_NO_THROW(cfg.reject_unused());

  const app::RenderOutputSettings defaults = app::read_render_output_settings(scene::Config::parse("{}", "empty.yaml"));
  ASSERT_TRUE(defaults.view.section_y_m.has_value());
  EXPECT_EQ(*defaults.view.section_y_m, 0.0);
  EXPECT_EQ(defaults.snapshot_times_s.size(), 6u);

  auto message = [](const std::string& yaml) -> std::string {
    const scene::Config c = scene::Config::parse(yaml, "bad.yaml");
    try {
      app::read_render_output_settings(c.section("render"));
      c.reject_unused();
    } catch (const scene::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message("render:\n  widht_px: 640\n").find("did you mean render.width_px"), std::string::npos)
      << message("render:\n  widht_px: 640\n");
  EXPECT_NE(message("render:\n  camera: sideways\n").find("render.camera"), std::string::npos);
  EXPECT_NE(message("render:\n  video_fps: 0\n").find("render.video_fps"), std::string::npos);
  EXPECT_NE(message("render:\n  snapshot_times_s: [2, 1]\n").find("increase"), std::string::npos);
  EXPECT_NE(message("render:\n  colour_range: [1]\n").find("render.colour_range"), std::string::npos);
  EXPECT_NE(message("render:\n  free_camera: {eye_m: [0, 0, 1], target_m: [0, 0, 1]}\n").find("coincide"),
            std::string::npos);
}

// --- the plot's force axis (docs/rendering.md, "Force axis") ---------------------------

namespace {

// the plot's left strip (tick labels of the force axis, the axis title; left of any
// curve point after the dig's first 0.1 s) of a snapshot with the plot
std::vector<std::uint8_t> force_label_strip(const render::Image& image, double plot_fraction) {
  std::vector<std::uint8_t> strip;
  for (int y = int(image.height * (1.0 - plot_fraction)) + 1; y < image.height; ++y)
    for (int x = 0; x < image.width / 5; ++x)
      for (int c = 0; c < 3; ++c) strip.push_back(image.pixel(x, y)[c]);
  return strip;
}

}  // namespace

TEST(RunRenderer, TheForceAxisStaysFixedWhileTheVideoPlaysAndDoublesOnlyWhenExceeded) {
  Scene s = small_scene();
  app::RenderOutputSettings settings = small_settings();
  settings.snapshot_plot = true;
  const auto dir = fresh_dir("axis");
  std::vector<std::array<double, 2>> ranges;  // after every rendered frame
  {
    app::RunRenderer renderer(settings, dir, "dig", kBucketMesh, s.bucket);
    std::vector<render::ForceSample> forces;
    for (int k = 1; k <= 100; ++k) {
      const double t = 0.01 * k, plot_t = t - 0.2;
      s.state.bodies[std::size_t(s.bucket)].pose.position_m.x() = -0.35 + 0.3 * t;
      forces.push_back({plot_t, 100.0 * std::max(0.0, plot_t), 50.0 * std::max(0.0, plot_t)});  // up to 80 N
      renderer.after_step(s.model, s.state, t, plot_t, forces);
      if (renderer.plot_force_range_N() && (ranges.empty() || *renderer.plot_force_range_N() != ranges.back()))
        ranges.push_back(*renderer.plot_force_range_N());
    }
    renderer.finish();
  }
  // one range for the whole video: 1.2 x the 200 N force limit, rounded up to 250 N
  ASSERT_EQ(ranges.size(), 1u);
  EXPECT_EQ(ranges[0], (std::array<double, 2>{-50.0, 250.0}));
  // and the pictures agree: the force labels of the plot at 0.4 s and 0.8 s are the same
  // pixels, although the data's maximum doubled in between
  const render::Image t04 = render::read_png((dir / "images/dig-T00.4s.png").string());
  const render::Image t08 = render::read_png((dir / "images/dig-T00.8s.png").string());
  EXPECT_EQ(force_label_strip(t04, settings.view.plot_fraction), force_label_strip(t08, settings.view.plot_fraction));

  // a force past the range: the top doubles (250 -> 500 -> 1000), once per exceedance, never shrinks
  Scene s2 = small_scene();
  app::RenderOutputSettings strong = small_settings();
  strong.snapshot_times_s = {};
  app::RunRenderer renderer(strong, fresh_dir("axis-grow"), "dig", kBucketMesh, s2.bucket);
  std::vector<render::ForceSample> forces;
  ranges.clear();
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.01 * k;
    forces.push_back({t, k == 50 ? 900.0 : 10.0, 5.0});  // one 900 N sample at 0.5 s
    renderer.after_step(s2.model, s2.state, t, t, forces);
    if (renderer.plot_force_range_N() && (ranges.empty() || *renderer.plot_force_range_N() != ranges.back()))
      ranges.push_back(*renderer.plot_force_range_N());
  }
  renderer.finish();
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_EQ(ranges[0], (std::array<double, 2>{-50.0, 250.0}));
  EXPECT_EQ(ranges[1], (std::array<double, 2>{-50.0, 1000.0}));
}

TEST(RunRenderer, TheForceAxisStartsFromTheForceLimitTheKeyOrTheBucketsPayload) {
  const Scene s = small_scene();
  app::RenderOutputSettings settings;
  // the real bucket's hull (0.166 x 0.31 x 0.152 m, slanted front) full of gravel at 2400 kg/m3 x 0.6
  const double payload_N = app::expected_payload_weight_N(s.model, s.bucket);
  EXPECT_GT(payload_N, 60.0);
  EXPECT_LT(payload_N, 120.0);  // 7.2 litres: 101 N
  EXPECT_EQ(app::expected_payload_weight_N(s.model, -1), 0.0);
  EXPECT_EQ(app::starting_plot_force_range_N(settings, s.model, s.bucket), (std::array<double, 2>{-50.0, 250.0}));
  settings.operator_force_limit_N = 600.0;  // 720 N -> 1000
  EXPECT_EQ(app::starting_plot_force_range_N(settings, s.model, s.bucket), (std::array<double, 2>{-200.0, 1000.0}));
  settings.operator_force_limit_N = 10.0;  // the payload wins: 1.2 x 101 N -> 200
  EXPECT_EQ(app::starting_plot_force_range_N(settings, s.model, s.bucket), (std::array<double, 2>{-40.0, 200.0}));

  const scene::Config cfg = scene::Config::parse("render:\n  plot_force_range_N: [-100, 300]\n", "test.yaml");
  settings = app::read_render_output_settings(cfg.section("render"));
  EXPECT_EQ(app::starting_plot_force_range_N(settings, s.model, s.bucket), (std::array<double, 2>{-100.0, 300.0}));
  const scene::Config bad = scene::Config::parse("render:\n  plot_force_range_N: [10, 300]\n", "bad.yaml");
  try {
    app::read_render_output_settings(bad.section("render"));
    ADD_FAILURE() << "a range above zero was accepted";
  } catch (const scene::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("render.plot_force_range_N"), std::string::npos) << e.what();
  }
}
