// pile.gate_lift_speed_m_s (docs/scene-format.md): the gate rises at that speed from the
// moment the fill is done and goes once its lower edge clears the highest grain; the flow's
// settling is timed from then. A protocol resumed from a checkpoint written while the gate
// rises goes on with the same State. The default (0) removes it in one step, as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/particles.h"
#include "dem/state_hash.h"
#include "scene/checkpoint.h"
#include "scene/config.h"
#include "scene/input_error.h"
#include "scene/pile_protocol.h"
#include "scene/pile_scene.h"

namespace {

const std::filesystem::path kSource(BUCKETDEM_SOURCE_DIR);
const std::filesystem::path kWork(BUCKETDEM_RUN_TEST_DIR);

constexpr double kLiftSpeed_m_s = 0.5;

// the small dig's 30-60 mm grains in a slice 0.2 m wide and 0.3 m long (about 60 grains)
const std::vector<std::string> kSlice = {"bin.width_m=0.2", "bin.frictionless_sides=true", "pile_box.length_m=0.3",
                                         "pile_box.start_x_m=0.3", "pile.flow_min_s=0.1", "pile.cut_slope_deg=0"};

scene::PileScene slice_scene(std::vector<std::string> sets) {
  return scene::read_pile_scene(scene::Config::load(kSource / "scenes/small-dig.yaml", sets),
                                kSource / "assets/prototypes.yaml");
}

std::vector<std::string> lifted(double speed_m_s) {
  std::vector<std::string> sets = kSlice;
  sets.push_back("pile.gate_lift_speed_m_s=" + std::to_string(speed_m_s));
  return sets;
}

double top_of_grains_m(const scene::PileScene& ps, const dem::State& state) {
  double top_m = 0.0;
  for (size_t i = 0; i < state.particles.size(); ++i)
    top_m = std::max(top_m, state.particles.position_m[i].z() +
                                state.particles.size_m[i] *
                                    ps.engine.model.shapes[static_cast<size_t>(state.particles.shape[i])]
                                        .shape.bounding_radius_m());
  return top_m;
}

TEST(GateLift, TheGateRisesClearOfTheGrainsThenGoesAndAResumedLiftGoesOnTheSame) {
  const scene::PileScene ps = slice_scene(lifted(kLiftSpeed_m_s));
  ASSERT_DOUBLE_EQ(ps.pile.gate_lift_speed_m_s, kLiftSpeed_m_s);
  const size_t gate = static_cast<size_t>(ps.bin.gate_body);
  dem::State state;
  dem::init_bodies(ps.engine.model, state);
  scene::PileProtocol protocol(ps.engine.model, ps.bin, ps.engine.gsd, ps.pile, ps.seed);
  while (protocol.progress().stage == scene::PileStage::fill) ASSERT_TRUE(protocol.advance(state));
  const double lift_start_s = state.time_s;
  // a few steps into the flow: still there, rising at the speed asked
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(protocol.advance(state));
  ASSERT_TRUE(state.bodies[gate].active);
  EXPECT_DOUBLE_EQ(state.bodies[gate].velocity_m_s.z(), kLiftSpeed_m_s);
  EXPECT_NEAR(state.bodies[gate].pose.position_m.z(), kLiftSpeed_m_s * (state.time_s - lift_start_s),
              kLiftSpeed_m_s * ps.engine.model.dt_s * 1.5);
  EXPECT_NE(protocol.describe().find("gate rising"), std::string::npos) << protocol.describe();
  const std::filesystem::path checkpoint = kWork / "gate-lift.ckpt";
  std::filesystem::create_directories(kWork);
  scene::save_checkpoint(checkpoint, state, ps.key);
  const scene::PileProgress rising = protocol.progress();

  // it goes in the first step its lower edge stands above every grain
  double gone_at_z_m = -1.0;
  while (state.bodies[gate].active) {
    ASSERT_TRUE(protocol.advance(state));
    if (!state.bodies[gate].active) gone_at_z_m = state.bodies[gate].pose.position_m.z();
  }
  EXPECT_GE(gone_at_z_m, top_of_grains_m(ps, state));
  EXPECT_LT(gone_at_z_m, top_of_grains_m(ps, state) + 2.0 * kLiftSpeed_m_s * ps.engine.model.dt_s + 0.01);
  EXPECT_EQ(state.bodies[gate].velocity_m_s, dem::Vec3::Zero());
  EXPECT_EQ(protocol.progress().stage, scene::PileStage::flow);  // the flow's settling starts now
  EXPECT_DOUBLE_EQ(protocol.progress().watch.stage_start_s, state.time_s);
  EXPECT_LT(std::min_element(state.particles.position_m.begin(), state.particles.position_m.end(),
                             [](const dem::Vec3& a, const dem::Vec3& b) { return a.x() < b.x(); })
                ->x(),
            ps.bin.box_min_x_m);  // grains ran out under it as it rose
  const std::int64_t compared_step = state.step + 50;
  while (state.step < compared_step) ASSERT_TRUE(protocol.advance(state));

  dem::State resumed_state = scene::load_checkpoint(checkpoint, ps.key);
  scene::PileProtocol resumed(ps.engine.model, ps.bin, ps.engine.gsd, ps.pile, ps.seed, rising);
  while (resumed_state.step < compared_step) ASSERT_TRUE(resumed.advance(resumed_state));
  EXPECT_EQ(dem::state_hash(resumed_state), dem::state_hash(state));
}

TEST(GateLift, WithoutItTheGateGoesAtOnceAndItIsInTheKey) {
  const scene::PileScene ps = slice_scene(kSlice);
  EXPECT_EQ(ps.pile.gate_lift_speed_m_s, 0.0);
  EXPECT_NE(ps.key, slice_scene(lifted(kLiftSpeed_m_s)).key);
  dem::State state;
  dem::init_bodies(ps.engine.model, state);
  scene::PileProtocol protocol(ps.engine.model, ps.bin, ps.engine.gsd, ps.pile, ps.seed);
  while (protocol.progress().stage == scene::PileStage::fill) ASSERT_TRUE(protocol.advance(state));
  EXPECT_FALSE(state.bodies[static_cast<size_t>(ps.bin.gate_body)].active);
}

TEST(GateLift, ABedRefusesIt) {
  std::vector<std::string> bed = lifted(kLiftSpeed_m_s);
  bed.push_back("pile.mode=bed");
  try {
    (void)slice_scene(bed);
    ADD_FAILURE() << "a gate lift was accepted in bed mode";
  } catch (const scene::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pile.gate_lift_speed_m_s"), std::string::npos) << e.what();
  }
}

}  // namespace
