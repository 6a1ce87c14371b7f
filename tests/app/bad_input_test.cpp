// Bad input never crashes the binary: each case ends with a documented exit code (at
// most 5), no signal, and a first line of stderr that names the file and the key, row
// or option. Every case is refused at start-up, before any pile is made.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_binary.h"

namespace {

namespace fs = std::filesystem;
using app_test::run;

const std::string kSmallDig = BUCKETDEM_SOURCE_DIR "/scenes/small-dig.yaml";

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("bucketdem-bad-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  // `run` of a scene into this test's folder, with extra arguments
  app_test::Result run_scene(const std::string& scene, const std::string& extra) const {
    return run("run " + scene + " --quiet --out " + (dir_ / "run").string() + " --cache " + (dir_ / "cache").string() +
               " " + extra);
  }
  app_test::Result run_small_dig(const std::string& extra) const { return run_scene(kSmallDig, extra); }
  bool pile_started() const { return fs::exists(dir_ / "cache" / "piles"); }

  fs::path dir_;
};

std::string first_line(const std::string& output) { return output.substr(0, output.find('\n')); }

// the documented codes only, never a signal (run() gives -1 for one)
void expect_code(const app_test::Result& r, int code) {
  EXPECT_EQ(r.code, code) << r.output.substr(0, 2000);
}

TEST_F(BadInput, ANonFinitePrototypeVertexNamesTheFileAndLine) {
  const fs::path file = write("p.yaml", "prototypes:\n  - name: tip\n    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,.nan]]\n");
  const auto r = run_small_dig("--set soil.prototypes=" + file.string());
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find(file.string() + ":3:"), std::string::npos) << r.output;
  EXPECT_FALSE(pile_started());
}

TEST_F(BadInput, ANonFiniteMeshVertexNamesTheFileAndPart) {
  std::ifstream in(BUCKETDEM_SOURCE_DIR "/assets/bucket.obj");
  std::string obj((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t first = obj.find("\nv ") + 1;
  obj.replace(first, obj.find('\n', first) - first, "v nan nan nan");
  const fs::path file = write("nan.obj", obj);
  const auto r = run_small_dig("--set bucket.mesh=" + file.string());
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find(file.string() + ": part 'bottom'"), std::string::npos) << r.output;
}

TEST_F(BadInput, ASelfReferencingAliasIsBadInputNotAStackOverflow) {
  const auto r = run_small_dig("--set 'render.snapshot_times_s=&a [1, *a]'");
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("--set render.snapshot_times_s"), std::string::npos) << r.output;
}

// a step that makes the pile take forever is refused by its cost at start-up
TEST_F(BadInput, AnEndlessRunIsRefusedByItsCostUnlessAllowed) {
  auto r = run_small_dig("--set time_step_fraction=1e-300");
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("time_step_fraction"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--allow-long-run"), std::string::npos) << r.output;
  r = run_scene(BUCKETDEM_SOURCE_DIR "/scenes/demo.yaml", "--set time_step_s=1e-320");  // no time_step_fraction
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("time_step_s"), std::string::npos) << r.output;
  r = run_small_dig("--set contact.particle_particle.normal_stiffness_N_m=1e300 --set time_step_fraction=0.5");
  expect_code(r, 3);
  EXPECT_FALSE(pile_started());
}

TEST_F(BadInput, StartUpChecksOfTheScenesValues) {
  auto r = run_small_dig("--set output.sample_interval_s=1e-12");
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("output.sample_interval_s"), std::string::npos) << r.output;
  r = run_small_dig("--set time_step_fraction=0");
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("time_step_fraction"), std::string::npos) << r.output;
  r = run_small_dig("--set 'soil.gsd=[]'");
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("soil.gsd"), std::string::npos) << r.output;
  r = run_small_dig("--set pile.height_m=0.5 --set pile.fill_margin=1.5");
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("pile.fill_margin"), std::string::npos) << r.output;
  r = run_small_dig("--set dig.duration_s=.nan");
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("dig.duration_s"), std::string::npos) << r.output;
  EXPECT_FALSE(pile_started());
}

// yaml-cpp keeps the first of two equal keys; the metadata reader took it silently
TEST_F(BadInput, ADuplicateKeyInMeasuredMetadataIsRefused) {
  write("m.csv", "time_s,fx_N,fz_N\n0,1,1\n");
  const fs::path meta = write("m.meta.yaml", "pile_height_m: 0.15\npile_height_m: 0.23\n");
  const auto r = run_small_dig("--measured " + (dir_ / "m.csv").string());
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find(meta.string() + ":2:"), std::string::npos) << r.output;
  EXPECT_NE(first_line(r.output).find("duplicate key"), std::string::npos) << r.output;
  EXPECT_FALSE(pile_started());
}

// a 1 MB cell was echoed whole, and every bad cell of a large file was stored
TEST_F(BadInput, AHugeCellIsQuotedInBriefAndTheIssuesAreCapped) {
  fs::copy_file(BUCKETDEM_SOURCE_DIR "/scenes/measured/small-dig-rig.meta.yaml", dir_ / "m.meta.yaml");
  std::string csv = "time_s,fx_N,fz_N,x_m,z_m,pitch_deg\n0,1,";
  csv.append(1 << 20, 'x').append(",0,0,0\n");
  for (int row = 0; row < 5000; ++row) csv.append(std::to_string(row + 1)).append(",bad,1,0,0,0\n");
  const fs::path file = write("m.csv", csv);
  const auto r = run_small_dig("--measured " + file.string());
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find(file.string() + ": invalid data"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_LT(r.output.size(), 20000u) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("(1048576 characters)"), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("... and "), std::string::npos) << r.output.substr(0, 4000);
  EXPECT_FALSE(pile_started());
}

// output that cannot be written is its own code (5), found before any work
TEST_F(BadInput, AnOutputFolderUnderAFileIsAnOutputError) {
  const fs::path file = write("plain-file", "x");
  const auto r = run("run " + kSmallDig + " --quiet --out " + (file / "run").string() + " --cache " +
                     (dir_ / "cache").string());
  expect_code(r, 5);
  EXPECT_NE(first_line(r.output).find(file.string()), std::string::npos) << r.output;
  EXPECT_FALSE(pile_started());
  expect_code(run("run " + kSmallDig + " --quiet --out ''"), 2);
}

TEST_F(BadInput, BenchRefusesBadAssetsAndOutputPathsBeforeTheBed) {
  auto r = run("bench --particles 10 --steps 1 --assets /nonexistent --cache " + (dir_ / "cache").string());
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("/nonexistent/prototypes.yaml"), std::string::npos) << r.output;
  fs::create_directories(dir_ / "garbage");
  write("garbage/prototypes.yaml", "prototypes: {{{ not yaml\n");
  r = run("bench --particles 10 --steps 1 --assets " + (dir_ / "garbage").string() + " --cache " +
          (dir_ / "cache").string());
  expect_code(r, 3);
  EXPECT_NE(first_line(r.output).find("garbage/prototypes.yaml"), std::string::npos) << r.output;
  r = run("bench --particles 10 --steps 1 --png /no/dir/x.png --cache " + (dir_ / "cache").string());
  expect_code(r, 5);
  EXPECT_NE(first_line(r.output).find("/no/dir/x.png"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "cache")) << "the bed was made before the check";
  const fs::path file = write("cache-file", "x");
  r = run("bench --particles 10 --steps 1 --cache " + file.string());
  expect_code(r, 5);
  EXPECT_NE(first_line(r.output).find(file.string()), std::string::npos) << r.output;
}

TEST_F(BadInput, ImgdiffRefusesOutOfRangeSettings) {
  const std::string images = BUCKETDEM_SOURCE_DIR "/docs/demo_dig_snapshot.png " BUCKETDEM_SOURCE_DIR "/docs/demo_dig_snapshot.png";
  for (const std::string bad : {"--tolerance -1", "--tolerance nan", "--tolerance 3x", "--max-fraction 2",
                                "--max-fraction nan", "--max-blob -5"}) {
    const auto r = run("imgdiff " + images + " " + bad);
    expect_code(r, 2);
    EXPECT_NE(first_line(r.output).find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.output;
  }
  expect_code(run("imgdiff " + images + " --out /no/dir/diff.png"), 5);
}

}  // namespace
