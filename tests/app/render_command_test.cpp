// `bucketdem render RUN_DIR` end to end through the binary, on a small run directory
// written by hand with the project's own writers (docs/run-output.md): a scene that
// extends scenes/base.yaml, run-request.txt, three snapshots of a heap in the pile box
// (and a fourth later than forces.csv, as a killed run leaves it), and forces.csv with
// the bucket pushing 25 cm towards the heap. No simulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "analysis/measured_csv.h"
#include "render/png_io.h"
#include "render/video_probe.h"
#include "scene/csv_writer.h"
#include "scene/prototype_library.h"
#include "scene/vtk_particles.h"

#include "run_binary.h"

namespace {

using app_test::Result;
using app_test::run;

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// the bucket's cutting edge along the bin at dig time t: 25 cm/s from x = -0.5 m
double bucket_x_m(double t_s) { return -0.5 + 0.25 * t_s; }

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() / ("bucketdem-render-" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    run_ = root_ / "run";
    const std::filesystem::path scene = root_ / "scene" / "tiny.yaml";
    write_text(scene, "extends: " BUCKETDEM_SOURCE_DIR "/scenes/base.yaml\n"
                      "render:\n  width_px: 320\n  height_px: 240\n  shadow_map_px: 512\n"
                      "  snapshot_times_s: [0, 0.5, 1.0]\n"
                      "output:\n  snapshot_interval_s: 0.5\n");
    write_text(run_ / "run-request.txt", scene.string() + "\nseed=2\n");  // an override of the run's

    // a heap in the pile box (x 0..0.4 m), across the bin; the same in every snapshot, so
    // that only the bucket differs between them
    std::vector<dem::ConvexPolyhedron> prototypes;
    for (const dem::ParticleShape& s : scene::load_prototype_library(BUCKETDEM_SOURCE_DIR "/assets/prototypes.yaml"))
      prototypes.push_back(s.shape);
    std::vector<dem::Vec3> positions, velocities;
    std::vector<dem::Quat> orientations;
    std::vector<double> sizes;
    std::vector<int> shapes;
    int k = 0;
    for (int row = 0; row < 4; ++row)
      for (int i = 0; i < 8 - 2 * row; ++i)
        for (int j = 0; j < 13; ++j, ++k) {
          positions.push_back({0.03 + 0.045 * (i + row), -0.27 + 0.045 * j, 0.02 + 0.04 * row});
          orientations.push_back(dem::Quat(Eigen::AngleAxisd(0.7 * k, dem::Vec3(1, 2, 3).normalized())));
          sizes.push_back(0.03);
          shapes.push_back(k % int(prototypes.size()));
          velocities.push_back({0.01 * row, 0, 0});
        }
    for (int s = 0; s < 4; ++s) {  // dig times 0, 0.5, 1.0 and 1.5 s (past forces.csv's end)
      char name[32];
      std::snprintf(name, sizeof name, "dig-%04d.vtp", s);
      std::filesystem::create_directories(run_ / "snapshots");
      scene::write_particles_vtp(run_ / "snapshots" / name,
                                 {0.5 * s, positions, orientations, sizes, shapes, velocities, prototypes, {}, {}});
    }

    // forces.csv as LoadCellRecorder writes it: rows at 0.01 ... 1.2 s, first contact at 0.2 s
    scene::CsvWriter csv(run_ / "forces.csv", {"time_s", "fx_N", "fz_N", "fy_N", "x_m", "z_m", "pitch_deg",
                                               "absolute_time_s", "payload_kg", "contacts", "kinetic_energy_J", "phase"});
    for (int r = 1; r <= 120; ++r) {
      const double t = 0.01 * r, since = t - 0.2;
      csv.row({since, since > 0 ? 150.0 * since : 0.0, since > 0 ? 60.0 * since : 0.0, 0.0, bucket_x_m(t), 0.04,
               t > 0.8 ? 25.0 * (t - 0.8) : 0.0, t, 0.0, 0.0, 0.0, t > 0.8 ? 1.0 : 0.0});
    }
    csv.save();
  }
  // BUCKETDEM_KEEP_TEST_OUTPUT=1 keeps the run directory and the images, to look at them
  void TearDown() override {
    if (!std::getenv("BUCKETDEM_KEEP_TEST_OUTPUT")) std::filesystem::remove_all(root_);
  }

  std::string out(const std::string& name) const { return (root_ / name).string(); }

  std::filesystem::path root_, run_;
};

// pixels of the bucket's loader yellow (0.80, 0.62, 0.10) however lit: red and green
// high, blue far below both; the gravel palette's greys and browns never are
struct Mask {
  int pixels = 0;
  double mean_x_px = 0.0;
  int min_x_px = 1 << 30;
};
Mask bucket_pixels(const render::Image& image) {
  Mask m;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] > 90 && p[1] > 0.6 * p[0] && p[1] < 0.95 * p[0] && p[2] < 0.35 * p[0]) {
        ++m.pixels;
        m.mean_x_px += x;
        m.min_x_px = std::min(m.min_x_px, x);
      }
    }
  if (m.pixels) m.mean_x_px /= m.pixels;
  return m;
}

}  // namespace

TEST_F(RenderCommand, HelpNamesTheOptions) {
  const Result r = run("render --help");
  EXPECT_EQ(r.code, 0);
  for (const char* word : {"RUN_DIR", "--measured", "--snapshots", "--video", "--set render.KEY=VALUE", "--out"})
    EXPECT_NE(r.output.find(word), std::string::npos) << word;
  EXPECT_NE(run("--help").output.find("render"), std::string::npos);  // listed among the commands
}

TEST_F(RenderCommand, RendersEverySnapshotWithAPoseTheMontageAndTheVideo) {
  const Result r = run("render " + run_.string() + " --out " + out("images") +
                       " --snapshots --video --set render.colour_by=palette");
  ASSERT_EQ(r.code, 0) << r.output;
  // the snapshot later than forces.csv has no pose: skipped, said so
  EXPECT_NE(r.output.find("dig-0003.vtp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("skipped"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(root_ / "images" / "dig-0003.png"));

  std::vector<render::Image> snapshots;
  for (const char* name : {"dig-0000.png", "dig-0001.png", "dig-0002.png"}) {
    ASSERT_TRUE(std::filesystem::exists(root_ / "images" / name)) << name << "\n" << r.output;
    snapshots.push_back(render::read_png((root_ / "images" / name).string()));
    EXPECT_EQ(snapshots.back().width, 320);
    EXPECT_EQ(snapshots.back().height, 240);
  }
  // montage: the snapshots nearest to T = 0, 0.5, 1.0 s after first contact (-0.2, 0.3,
  // 0.8 s: all three), two columns
  const render::Image montage = render::read_png(out("images/montage.png"));
  EXPECT_EQ(montage.width, 2 * 320 + 3 * 6);
  EXPECT_EQ(montage.height, 2 * 240 + 3 * 6);
  // the video: one frame per snapshot with a pose, at 1 / 0.5 s = 2 fps
  const render::VideoProbe video = render::probe_video(out("images/dig.mp4"));
  EXPECT_EQ(video.frames, 3);
  EXPECT_EQ(video.width_px, 320);
  EXPECT_NEAR(video.fps, 2.0, 1e-9);

  // the bucket is drawn where forces.csv puts it: its yellow moves right (+x) by the
  // 25 cm it travelled between dig times 0 and 1 s, the heap's pixels stay
  const Mask at0 = bucket_pixels(snapshots[0]), at1 = bucket_pixels(snapshots[2]);
  ASSERT_GT(at0.pixels, 50) << "no bucket in the first snapshot";
  ASSERT_GT(at1.pixels, 50) << "no bucket in the last snapshot";
  const double px_per_m = 320.0 / 2.3;  // the side view frames the 2 m bin and its margins (roughly)
  EXPECT_GT(at1.mean_x_px - at0.mean_x_px, 0.5 * 0.25 * px_per_m);
  EXPECT_LT(at1.mean_x_px - at0.mean_x_px, 2.0 * 0.25 * px_per_m);
  EXPECT_NE(snapshots[0].rgba, snapshots[1].rgba);
}

// render.camera: dig_window from the run's scene and forces.csv's start: the bucket's back
// at the frame's left margin, the bucket drawn larger than in the whole-bin side view
TEST_F(RenderCommand, TheDigWindowFramesTheBucketFromItsStart) {
  const std::string view = " --set render.colour_by=palette --set render.legend=false";
  const Result window = run("render " + run_.string() + " --out " + out("window") + view +
                            " --set render.camera=dig_window");
  ASSERT_EQ(window.code, 0) << window.output;
  const Result side = run("render " + run_.string() + " --out " + out("side") + view);
  ASSERT_EQ(side.code, 0) << side.output;
  const Mask framed = bucket_pixels(render::read_png(out("window/dig-0000.png")));
  const Mask whole = bucket_pixels(render::read_png(out("side/dig-0000.png")));
  // the window (x from the bucket's back at -0.666 m to 0.42 m) is wider than 4:3 against its
  // 0.475 m height: its width fills the 320 px but for render.view_margin 0.08 each side
  EXPECT_NEAR(framed.min_x_px, 320.0 * 0.08 / 1.16, 3.0);
  EXPECT_GT(framed.pixels, 2.5 * whole.pixels);
}

TEST_F(RenderCommand, MeasuredDataAddDashedCurvesToThePlotOnly) {
  // a measurement: 1.5 s in the air, then the forces rise (first contact at 1.5 s)
  analysis::Record m;
  for (int i = 0; i <= 250; ++i) {
    const double t = 0.01 * i, since = std::max(0.0, t - 1.5);
    m.time_s.push_back(t);
    m.force(analysis::Component::horizontal).push_back(120.0 * since);
    m.force(analysis::Component::vertical).push_back(40.0 * since);
    m.x_m.push_back(bucket_x_m(t));
    m.z_m.push_back(0.04);
    m.pitch_deg.push_back(0.0);
  }
  analysis::write_measured_csv(root_ / "m.csv", m);
  const std::string metadata =
             "pile_height_m: 0.23\ninitial_elevation_m: 0.04\ngravel: angular\nsampling_rate_Hz: 100\n"
             "sign_conventions:\n  horizontal_force_positive: against_motion\n  vertical_force_positive: down\n"
             "synthetic: true\n";
  write_text(root_ / "m.meta.yaml", metadata);
  const std::string plot = " --set render.snapshot_plot=true --set render.colour_by=palette";
  const Result with = run("render " + run_.string() + " --out " + out("with") + " --measured " + out("m.csv") + plot);
  ASSERT_EQ(with.code, 0) << with.output;
  const Result without = run("render " + run_.string() + " --out " + out("without") + plot);
  ASSERT_EQ(without.code, 0) << without.output;
  const render::Image a = render::read_png(out("with/dig-0002.png")), b = render::read_png(out("without/dig-0002.png"));
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  int differ_view = 0, differ_plot = 0;
  const int plot_top = int(0.68 * a.height);  // render.plot_fraction 0.32, at the bottom
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (a.at(x, y) != b.at(x, y)) ++(y < plot_top - 1 ? differ_view : differ_plot);
  EXPECT_EQ(differ_view, 0);
  EXPECT_GT(differ_plot, 100);

  // a measurement that does not validate: exit 3, naming it
  write_text(root_ / "bad.csv", "time_s,fx_N,fz_N,x_m,z_m,pitch_deg\n0,1,2,3,4,five\n");
  write_text(root_ / "bad.meta.yaml", metadata);
  const Result bad = run("render " + run_.string() + " --out " + out("bad") + " --measured " + out("bad.csv"));
  EXPECT_EQ(bad.code, 3) << bad.output;
  EXPECT_NE(bad.output.find("bad.csv"), std::string::npos) << bad.output;
}

TEST_F(RenderCommand, BadInputExitsThreeNamingTheFile) {
  // a mangled snapshot
  const std::filesystem::path vtp = run_ / "snapshots" / "dig-0001.vtp";
  write_text(vtp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\">\n<PolyData>\n");
  Result r = run("render " + run_.string() + " --out " + out("x"));
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find(vtp.string()), std::string::npos) << r.output;

  // forces.csv with a bad cell
  write_text(run_ / "forces.csv", "time_s,fx_N,fz_N,x_m,z_m,pitch_deg,absolute_time_s\n0,1,2,3,4,5,0.01\n0,1,2,x,4,5,0.02\n");
  r = run("render " + run_.string() + " --out " + out("x"));
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find((run_ / "forces.csv").string() + ":3: column 4"), std::string::npos) << r.output;
  std::filesystem::remove(run_ / "forces.csv");
  r = run("render " + run_.string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("forces.csv: cannot open"), std::string::npos) << r.output;

  // not a run directory
  r = run("render " + out("nowhere"));
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("run-request.txt"), std::string::npos) << r.output;

  // a misspelt render key is the scene reader's error (exit 3), a physics key is refused (exit 2)
  r = run("render " + run_.string() + " --set render.widht_px=100");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("render.width_px"), std::string::npos) << r.output;
  r = run("render " + run_.string() + " --set bucket.friction_deg=10");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("only render.KEY=VALUE"), std::string::npos) << r.output;
  EXPECT_EQ(run("render").code, 2);
  EXPECT_EQ(run("render " + run_.string() + " --frobnicate").code, 2);
}

TEST_F(RenderCommand, ARunWhoseForcesCoverNoSnapshotDrawsNothingAndSaysWhy) {
  scene::CsvWriter csv(run_ / "forces.csv", {"time_s", "fx_N", "fz_N", "x_m", "z_m", "pitch_deg", "absolute_time_s"});
  for (int r = 0; r < 10; ++r) csv.row({5.0 + 0.01 * r, 0, 0, -0.5, 0.04, 0, 5.0 + 0.01 * r});  // dig times 5 ... 5.09 s
  csv.save();
  const Result r = run("render " + run_.string() + " --out " + out("none") + " --video");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("forces.csv: no snapshot lies within its times"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(root_ / "none" / "dig.mp4"));
}

// an output folder that holds an earlier render's images is refused (exit 5) unless --force
// clears them first, so that a render with fewer snapshots leaves none of the earlier one's
// behind; a folder that holds any other file (a run's) is refused with --force too, untouched
TEST_F(RenderCommand, AFolderWithAnEarlierRenderIsRefusedUnlessForced) {
  const std::string command = "render " + run_.string() + " --out " + out("again") + " --snapshots";
  ASSERT_EQ(run(command).code, 0);
  write_text(root_ / "again" / "dig-0009.png", "an image of an earlier render with more snapshots");
  Result r = run(command);
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("--out " + out("again") + ": the folder holds an earlier render's images"), std::string::npos)
      << r.output;
  EXPECT_TRUE(std::filesystem::exists(root_ / "again" / "dig-0009.png"));
  r = run(command + " --force");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(root_ / "again" / "dig-0009.png"));
  EXPECT_TRUE(std::filesystem::exists(root_ / "again" / "montage.png"));

  r = run("render " + run_.string() + " --out " + run_.string() + " --force");
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("which no render writes"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(run_ / "forces.csv"));
}
