// The surface profile, the slope fit and the bulk unit weight's region against packings whose
// surface is known by construction: stacks of cubes hung from a known surface, each stack's top
// up to half a cube under it.
#include "scene/pile_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "dem/particles.h"
#include "dem/random.h"
#include "scene/prototype_library.h"

namespace {

constexpr double kSize_m = 0.01;   // cube edge
constexpr double kWidth_m = 0.10;  // across the profile (y)

struct Stack {
  dem::Model model;
  dem::State state;
};

// on a square grid of pitch kSize_m, a stack of cubes down to the floor whose top lies a random
// 0 to kSize_m / 2 under surface_m(x): a rough surface, as grains make, with no two stacks in step
template <class Surface>
Stack cube_stack(double length_m, Surface surface_m) {
  Stack s;
  s.model.shapes = scene::load_prototype_library(std::filesystem::path(BUCKETDEM_SOURCE_DIR) /
                                                 "assets/prototypes.yaml");
  const int cube = 0;
  std::uint64_t stack = 0;
  for (double x = 0.5 * kSize_m; x < length_m; x += kSize_m)
    for (double y = 0.5 * kSize_m; y < kWidth_m; y += kSize_m, ++stack)
      for (double z = surface_m(x) - (0.5 + 0.5 * dem::random_uniform(1, 0, stack)) * kSize_m; z > 0.0; z -= kSize_m)
        dem::add_particle(s.model, s.state, cube, kSize_m, dem::Pose{dem::Vec3(x, y, z), dem::Quat::Identity()});
  return s;
}

// columns two stacks wide, so that every column holds the same arrangement of stacks (a width off
// the grid's pitch would alternate them and zigzag the profile, which random grains do not)
std::vector<scene::SurfacePoint> profile(const Stack& s, double length_m) {
  return scene::surface_profile(s.state, 0.0, length_m, 2.0 * kSize_m, 0.0, kWidth_m, kSize_m);
}

TEST(SurfaceProfile, AFlatSurfaceReadsTheSameHeightWhateverItsDepth) {
  for (const double depth_m : {0.05, 0.30}) {
    const Stack s = cube_stack(0.15, [&](double) { return depth_m; });
    for (const scene::SurfacePoint& q : profile(s, 0.15))
      EXPECT_NEAR(q.z_m, depth_m - 0.25 * kSize_m, 0.1 * kSize_m) << "bed " << depth_m << " m deep, column at x = " << q.x_m;
  }
}

TEST(SurfaceProfile, TheFittedSlopeIsThePlanesAngle) {
  // a heap rising away from x = 0 at angle theta, 0.23 m high, as the pile's face
  for (const double angle_deg : {25.0, 35.0}) {
    const double rise = std::tan(angle_deg * std::numbers::pi / 180.0), height_m = 0.23;
    const double length_m = height_m / rise + 0.05;
    const Stack s = cube_stack(length_m, [&](double x) { return std::min(height_m, rise * x); });
    const scene::SlopeFit fit = scene::fit_slope(profile(s, length_m), height_m);
    ASSERT_GE(fit.points, 3);
    EXPECT_NEAR(fit.angle_deg, angle_deg, 0.5) << fit.points << " columns";
  }
}

TEST(SurfaceProfile, OneGrainRestingOnTheSurfaceRaisesItsColumnByLessThanHalfItsSize) {
  Stack s = cube_stack(0.15, [](double) { return 0.10; });
  const double before_m = profile(s, 0.15).front().z_m;
  // a smaller cube on the first column, its top 8 mm above the surface: the column's highest
  const double size_m = 0.008;
  dem::add_particle(s.model, s.state, 0, size_m, dem::Pose{dem::Vec3(0.005, 0.05, 0.104), dem::Quat::Identity()});
  const double after_m = profile(s, 0.15).front().z_m;
  EXPECT_GT(after_m, before_m);
  EXPECT_LT(after_m - before_m, 0.5 * size_m);  // the layer's median: the many under it, not the one on top
}

// A face that reaches back past the box's middle, as in a box lengthened for a cut face (the
// H = 0.31 m pile): the region the bulk unit weight is read in must hold no air above the face.
TEST(PileFigures, TheUnitWeightRegionStartsBehindTheCrestWhenTheFaceReachesPastTheBoxsMiddle) {
  const double height_m = 0.20, rise = std::tan(30.0 * std::numbers::pi / 180.0), length_m = 0.46;
  const Stack s = cube_stack(length_m, [&](double x) { return std::min(height_m, rise * x); });
  scene::BinBodies bin;
  bin.bin_min_x_m = bin.box_min_x_m = 0.0;  // the gate at the face's foot
  bin.box_max_x_m = bin.bin_max_x_m = length_m;
  bin.inner_min_y_m = 0.0;
  bin.inner_max_y_m = kWidth_m;
  const scene::PileFigures f = scene::measure_pile(s.model, s.state, bin, height_m, kSize_m, false);
  ASSERT_GE(f.slope.points, 3);
  const double top_m = f.unit_weight_region_hi_m.z();
  const auto air_between = [&](double from_x_m) {
    for (const scene::SurfacePoint& q : f.profile)
      if (q.x_m >= from_x_m && q.x_m < f.unit_weight_region_hi_m.x() && q.z_m < top_m) return true;
    return false;
  };
  // the box's middle lies on the face, under the region's top: the case is there to be missed
  ASSERT_TRUE(air_between(0.5 * length_m));
  EXPECT_FALSE(air_between(f.unit_weight_region_lo_m.x())) << "region from x = " << f.unit_weight_region_lo_m.x();
  // solid cubes: a solid fraction of 1, but for one column's worth at the region's ends in x
  const double ends = kSize_m / (f.unit_weight_region_hi_m.x() - f.unit_weight_region_lo_m.x());
  EXPECT_NEAR(f.solid_fraction, 1.0, ends);
}

}  // namespace
