// frame_of_state's choice of the floor among the bodies' parts: the lowest-topped wide
// slab, whatever order the parts come in, and every other part still drawn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/frame_of_state.h"
#include "dem/particles.h"
#include "scene/bin_settings.h"

namespace {

// a wide shelf at z = 0.2 listed before the real floor (top z = 0), and a side plate
dem::Model shelf_then_floor(bool floor_first) {
  dem::Model model;
  dem::KinematicBody bin{"bin", {}};
  const dem::KinematicPart shelf{"shelf", scene::box_slab({-0.5, -0.3, 0.18}, {0.5, 0.3, 0.2}), 1};
  const dem::KinematicPart floor{"floor", scene::box_slab({-0.6, -0.32, -0.02}, {0.6, 0.32, 0.0}), 1};
  const dem::KinematicPart side{"side", scene::box_slab({-0.6, 0.30, 0.0}, {0.6, 0.32, 0.3}), 1};
  bin.parts = floor_first ? std::vector{floor, shelf, side} : std::vector{shelf, floor, side};
  model.bodies.push_back(bin);
  return model;
}

bool has_plate_with_top(const render::FrameScene& frame, double top_z_m) {
  return std::any_of(frame.bin_plates.begin(), frame.bin_plates.end(), [&](const render::BinPlate& p) {
    return std::abs(p.centre_m.z() + p.half_extents_m.z() - top_z_m) < 1e-12;
  });
}

}  // namespace

TEST(FrameOfState, ALowerWidePartAfterAHigherOneIsTheFloorAndTheHigherOneIsStillDrawn) {
  for (const bool floor_first : {true, false}) {
    const dem::Model model = shelf_then_floor(floor_first);
    dem::State state;
    dem::init_bodies(model, state);
    const render::FrameScene frame = app::frame_of_state(model, state);
    EXPECT_DOUBLE_EQ(frame.floor_height_m, 0.0) << "floor first: " << floor_first;
    ASSERT_EQ(frame.bin_plates.size(), 2u) << "floor first: " << floor_first;  // shelf and side plate
    EXPECT_TRUE(has_plate_with_top(frame, 0.2)) << "the shelf was dropped (floor first: " << floor_first << ")";
    EXPECT_TRUE(has_plate_with_top(frame, 0.3));
  }
}

TEST(FrameOfState, WithoutAWidePartTheFloorStaysAtZeroAndEveryPartIsDrawn) {
  dem::Model model;
  model.bodies.push_back({"posts", {{"a", scene::box_slab({0, 0, 0}, {0.02, 0.02, 0.3}), 1},
                                    {"b", scene::box_slab({0.5, 0, 0}, {0.52, 0.02, 0.3}), 1}}});
  dem::State state;
  dem::init_bodies(model, state);
  const render::FrameScene frame = app::frame_of_state(model, state);
  EXPECT_EQ(frame.floor_height_m, 0.0);
  EXPECT_EQ(frame.bin_plates.size(), 2u);
}
