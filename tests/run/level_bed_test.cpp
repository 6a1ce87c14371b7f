// pile.mode bed (docs/scene-format.md): the pile protocol fills the box, lets it settle with
// the gate in place, strikes off every grain above H and lets the rest settle, so the box
// holds a level bed; the mode is part of the pile cache's key, and a protocol resumed from
// a checkpoint written as the strike-off's settling begins ends with the same State.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "dem/particles.h"
#include "dem/state_hash.h"
#include "scene/checkpoint.h"
#include "scene/config.h"
#include "scene/input_error.h"
#include "scene/pile_figures.h"
#include "scene/pile_protocol.h"
#include "scene/pile_scene.h"

namespace {

const std::filesystem::path kSource(BUCKETDEM_SOURCE_DIR);
const std::filesystem::path kWork(BUCKETDEM_RUN_TEST_DIR);

// the small dig's 30-60 mm grains in a slice 0.2 m wide and 0.3 m long (about 60 grains)
const std::vector<std::string> kBed = {
    "pile.mode=bed",         "pile.cut_slope_deg=0",   "bin.width_m=0.2",    "bin.frictionless_sides=true",
    "pile_box.length_m=0.3", "pile_box.start_x_m=0.3", "pile.flow_min_s=0.1"};

scene::PileScene bed_scene(std::vector<std::string> sets) {
  return scene::read_pile_scene(scene::Config::load(kSource / "scenes/small-dig.yaml", sets),
                                kSource / "assets/prototypes.yaml");
}

TEST(LevelBed, IsStruckOffLevelWithTheGateInPlaceAndResumesExactly) {
  const scene::PileScene ps = bed_scene(kBed);
  ASSERT_EQ(ps.pile.mode, scene::PileMode::bed);
  dem::State state;
  dem::init_bodies(ps.engine.model, state);
  scene::PileProtocol protocol(ps.engine.model, ps.bin, ps.engine.gsd, ps.pile, ps.seed);
  while (protocol.progress().stage != scene::PileStage::trim) ASSERT_TRUE(protocol.advance(state));
  EXPECT_GT(protocol.progress().removed_by_trim, 0);  // filled above H
  const std::filesystem::path checkpoint = kWork / "level-bed-trim.ckpt";
  std::filesystem::create_directories(kWork);
  scene::save_checkpoint(checkpoint, state, ps.key);
  const scene::PileProgress at_trim = protocol.progress();
  protocol.driver().run(state);
  EXPECT_EQ(protocol.progress().stage, scene::PileStage::done);
  EXPECT_TRUE(state.bodies[static_cast<size_t>(ps.bin.gate_body)].active);
  const double h = ps.pile.height_m, d_max = ps.engine.gsd.max_size_m();
  for (const dem::Vec3& x : state.particles.position_m) {
    ASSERT_LE(x.z(), h + 0.25 * d_max);    // struck off; settling moves them little
    ASSERT_GE(x.x(), ps.bin.box_min_x_m);  // nothing ran out past the gate
  }
  // level: every column of the surface stands within a largest grain of H
  const std::vector<scene::SurfacePoint> surface = scene::surface_profile(
      state, ps.bin.box_min_x_m, ps.bin.box_max_x_m, 1.5 * d_max, ps.bin.inner_min_y_m, ps.bin.inner_max_y_m, d_max);
  ASSERT_GE(surface.size(), 2u);
  for (const scene::SurfacePoint& q : surface) EXPECT_NEAR(q.z_m, h, d_max) << "column at x = " << q.x_m;
  std::printf("level bed: %zu grains, %d struck off, surface %.3f-%.3f m (H %.3f m), %.2f s simulated\n",
              state.particles.size(), protocol.progress().removed_by_trim,
              std::min_element(surface.begin(), surface.end(), [](auto& a, auto& b) { return a.z_m < b.z_m; })->z_m,
              std::max_element(surface.begin(), surface.end(), [](auto& a, auto& b) { return a.z_m < b.z_m; })->z_m, h,
              state.time_s);
  dem::State resumed_state = scene::load_checkpoint(checkpoint, ps.key);
  scene::PileProtocol resumed(ps.engine.model, ps.bin, ps.engine.gsd, ps.pile, ps.seed, at_trim);
  resumed.driver().run(resumed_state);
  EXPECT_EQ(resumed_state.step, state.step);
  EXPECT_EQ(dem::state_hash(resumed_state), dem::state_hash(state));
}

TEST(LevelBed, TheModeIsInTheCacheKeyAndRefusesACutSlope) {
  std::vector<std::string> slope = kBed;
  slope.front() = "pile.mode=slope";
  EXPECT_NE(bed_scene(kBed).key, bed_scene(slope).key);
  std::vector<std::string> cut = kBed;
  cut[1] = "pile.cut_slope_deg=20";
  try {
    (void)bed_scene(cut);
    ADD_FAILURE() << "a cut slope was accepted in bed mode";
  } catch (const scene::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pile.cut_slope_deg"), std::string::npos) << e.what();
  }
}

}  // namespace
