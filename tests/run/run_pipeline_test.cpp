// The run pipeline end to end on the reduced scene (reduced_dig.yaml: 20-40 mm
// particles, H = 0.23 m): the pile's figures against the paper's, the dig's record
// against what the operator model and statics require, and bad scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/pile_cache.h"
#include "app/run_scene.h"
#include "dem/particles.h"
#include "dem/state_hash.h"
#include "scene/checkpoint.h"
#include "scene/config.h"
#include "scene/input_error.h"
#include "scene/pile_protocol.h"
#include "scene/pile_scene.h"
#include "scene/trajectory_settings.h"

namespace {

const std::filesystem::path kSource(BUCKETDEM_SOURCE_DIR);
const std::filesystem::path kWork(BUCKETDEM_RUN_TEST_DIR);
const std::filesystem::path kScene = kSource / "tests/run/reduced_dig.yaml";

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  double at(size_t row, const std::string& column) const {
    for (size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == column) return rows.at(row).at(c);
    throw std::runtime_error("no column " + column);
  }
};

Table read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  Table t;
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) t.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
    t.rows.push_back(values);
  }
  return t;
}

TEST(RunPipeline, ReducedPileStandsAtASlopeWithThePapersUnitWeight) {
  const scene::Config cfg = scene::Config::load(kScene);
  const scene::PileScene ps = scene::read_pile_scene(cfg, kSource / "assets/prototypes.yaml");
  app::ProgressLine progress(true);
  const app::Pile pile = app::obtain_pile(ps, {kWork / "cache", 30.0, false}, progress);
  const scene::PileFigures& f = pile.figures;
  std::printf("reduced pile: %d particles, %d drops, %d trimmed, slope %.1f deg (%d points, rms %.4f m), "
              "bulk unit weight %.2f kN/m^3 (solid fraction %.3f), %.2f s simulated in %.0f s wall, "
              "unsettled stages %d\n",
              f.particles, pile.protocol.batches, pile.protocol.removed_by_trim, f.slope.angle_deg, f.slope.points,
              f.slope.rms_residual_m, f.bulk_unit_weight_kN_m3, f.solid_fraction, pile.state.time_s,
              pile.generation_wall_s, pile.protocol.unsettled_stages);
  EXPECT_GT(f.particles, 1000);
  EXPECT_GT(pile.protocol.removed_by_trim, 0);  // the box was filled above H
  for (const dem::Vec3& x : pile.state.particles.position_m) ASSERT_LE(x.z(), ps.pile.height_m + 0.04);
  EXPECT_FALSE(pile.state.bodies[static_cast<size_t>(ps.bin.gate_body)].active);
  EXPECT_GE(f.slope.points, 3);
  // One pile's slope is one draw of a chaotic outcome: eleven piles of this scene (seeds
  // 1-6 and 1-5 on two engines whose last bits differ) gave 25.2 +- 3.4 deg, from 20.1 to
  // 30.8 (docs/benchmarks.md). The bounds are that mean -3 and +3.7 std, so the test fails
  // a pile that slumps or heaps, not a change of last bits (a bound of 25 deg would lie
  // inside the spread: eight of the eleven piles are under it). The paper's 31 deg is a
  // known gap of the model (README).
  EXPECT_GE(f.slope.angle_deg, 15.0);
  EXPECT_LE(f.slope.angle_deg, 38.0);
  EXPECT_NEAR(f.bulk_unit_weight_kN_m3, 14.3, 0.15 * 14.3);
}

// scenes/small-dig.yaml cuts its slope at 25 deg before the gate goes: at that moment no
// centroid lies above the plane and the count removed is what the box lost; after the
// gate goes the face, under the soil's repose, stands: no grain runs out beyond one
// largest size in front of the gate's foot, none stands a largest size above the plane. A
// protocol resumed from a checkpoint written as the flow begins ends with the same State.
TEST(RunPipeline, ACutSlopeIsCutBeforeTheGateGoesAndStands) {
  const scene::Config cfg = scene::Config::load(kSource / "scenes/small-dig.yaml");
  const scene::PileScene ps = scene::read_pile_scene(cfg, kSource / "assets/prototypes.yaml");
  ASSERT_GT(ps.pile.cut_slope_deg, 0.0);
  const double rise = std::tan(ps.pile.cut_slope_deg * std::acos(-1.0) / 180.0);
  const double toe_x_m = ps.bin.box_min_x_m, d_max_m = ps.engine.gsd.max_size_m();
  auto above_plane_m = [&](const dem::Vec3& x) { return x.z() - ps.bin.floor_z_m - rise * (x.x() - toe_x_m); };
  dem::State state;
  dem::init_bodies(ps.engine.model, state);
  scene::PileProtocol protocol(ps.engine.model, ps.bin, ps.engine.gsd, ps.pile, ps.seed);
  size_t before = 0;
  while (protocol.progress().stage == scene::PileStage::fill) {
    before = state.particles.size();
    ASSERT_TRUE(protocol.advance(state));
  }
  EXPECT_GT(protocol.progress().removed_by_cut, 0);
  EXPECT_EQ(static_cast<size_t>(protocol.progress().removed_by_cut), before - state.particles.size());
  EXPECT_FALSE(state.bodies[static_cast<size_t>(ps.bin.gate_body)].active);
  for (const dem::Vec3& x : state.particles.position_m) ASSERT_LE(above_plane_m(x), 0.0);
  const std::filesystem::path checkpoint = kWork / "cut-pile-flow.ckpt";
  std::filesystem::create_directories(kWork);
  scene::save_checkpoint(checkpoint, state, ps.key);
  const scene::PileProgress at_flow = protocol.progress();
  while (protocol.advance(state)) {
  }
  dem::State resumed_state = scene::load_checkpoint(checkpoint, ps.key);
  scene::PileProtocol resumed(ps.engine.model, ps.bin, ps.engine.gsd, ps.pile, ps.seed, at_flow);
  resumed.driver().run(resumed_state);
  EXPECT_EQ(resumed.progress().stage, scene::PileStage::done);
  EXPECT_EQ(resumed_state.step, state.step);
  EXPECT_EQ(dem::state_hash(resumed_state), dem::state_hash(state));
  double highest_m = -1.0, front_x_m = 1e9;
  for (const dem::Vec3& x : state.particles.position_m) {
    highest_m = std::max(highest_m, above_plane_m(x));
    front_x_m = std::min(front_x_m, x.x());
  }
  std::printf("cut pile: %zu grains, %d cut, highest centroid %.3f m above the plane, front centroid at x = %.3f m "
              "(toe %.3f m), %.2f s simulated\n",
              state.particles.size(), protocol.progress().removed_by_cut, highest_m, front_x_m, toe_x_m, state.time_s);
  EXPECT_LT(highest_m, d_max_m);
  EXPECT_GT(front_x_m, toe_x_m - d_max_m);
}

TEST(RunPipeline, ReducedDigPushesToTheLimitAndWeighsItsPayload) {
  app::RunOptions o;
  o.scene = kScene;
  o.out_dir = kWork / "dig";
  o.cache_dir = kWork / "cache";
  o.threads = 2;
  app::run_scene(o);
  const Table t = read_csv(o.out_dir / "forces.csv");
  ASSERT_GT(t.rows.size(), 100u);

  // nothing has touched yet: no force at all. (The rows are means over their 0.01 s and
  // `contacts` is counted at their end, so a row without contacts after one without may
  // still hold a grain's bounce in between: in the hold, one grain rattling on the bucket
  // touches it at some steps and not at others. Before the first contact, found step by
  // step, the rows' whole intervals are free of contacts.)
  int before_contact = 0;
  for (size_t r = 0; r < t.rows.size(); ++r)
    if (t.at(r, "time_s") < 0.0) {
      ++before_contact;
      EXPECT_EQ(t.at(r, "fx_N"), 0.0) << "row " << r;
      EXPECT_EQ(t.at(r, "fz_N"), 0.0) << "row " << r;
    }
  EXPECT_GT(before_contact, 5);  // the approach
  // the push: the horizontal force rises to the limit, and the switch comes with it
  size_t first_rotate = t.rows.size();
  for (size_t r = 0; r < t.rows.size(); ++r)
    if (t.at(r, "phase") == 1) {
      first_rotate = r;
      break;
    }
  ASSERT_LT(first_rotate, t.rows.size()) << "the operator never switched to rotate+lift";
  const double limit_N =
      scene::read_trajectory_settings(scene::Config::load(kScene).section("trajectory")).operator_settings.force_limit_N;
  EXPECT_GE(t.at(first_rotate - 1, "fx_N"), limit_N) << "switched before the force limit";
  for (size_t r = 0; r + 1 < first_rotate; ++r)
    EXPECT_LT(t.at(r, "fx_N"), limit_N) << "row " << r << " passed the limit";
  double early = 0, late = 0;
  const size_t contact = [&] {
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (t.at(r, "contacts") > 0) return r;
    return t.rows.size();
  }();
  ASSERT_LT(contact + 10, first_rotate);
  const size_t third = (first_rotate - contact) / 3;
  for (size_t r = contact; r < contact + third; ++r) early += t.at(r, "fx_N") / static_cast<double>(third);
  for (size_t r = first_rotate - third; r < first_rotate; ++r) late += t.at(r, "fx_N") / static_cast<double>(third);
  EXPECT_GT(late, 2.0 * early) << "the horizontal force does not rise during the push";
  EXPECT_NEAR(t.at(contact, "time_s"), 0.0, 0.011);  // time 0 at first contact

  // the end: held still, the vertical force is the payload's weight
  const size_t last = t.rows.size() - 1;
  ASSERT_EQ(t.at(last, "phase"), 2) << "the run did not end in the hold";
  double fz = 0.0, payload = 0.0;
  const size_t n = 20;  // the last 0.2 s
  for (size_t r = last + 1 - n; r <= last; ++r) {
    fz += t.at(r, "fz_N") / n;
    payload += t.at(r, "payload_kg") / n;
  }
  std::printf("reduced dig: switch at t = %.2f s, payload %.2f kg, final vertical force %.2f N (weight %.2f N)\n",
              t.at(first_rotate, "time_s"), payload, fz, payload * 9.81);
  ASSERT_GT(payload, 0.5);
  EXPECT_NEAR(fz, payload * 9.81, 0.05 * payload * 9.81);
}

TEST(RunCommand, BadScenesStopBeforeAnyWork) {
  app::RunOptions o;
  o.scene = kScene;
  o.out_dir = kWork / "bad";
  o.cache_dir = kWork / "bad-cache";
  o.progress = false;
  o.overrides = {"pile.heigth_m=0.2"};
  EXPECT_THROW(app::run_scene(o), scene::InputError);
  o.overrides = {"pile.height_m=2"};  // above the box
  EXPECT_THROW(app::run_scene(o), scene::InputError);
  o.overrides = {"bucket.mesh=/nonexistent.obj"};
  EXPECT_THROW(app::run_scene(o), scene::InputError);
  EXPECT_FALSE(std::filesystem::exists(kWork / "bad-cache"));  // no pile was started
}

}  // namespace
