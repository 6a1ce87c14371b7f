// The force plot's fixed range: where it starts, and that it grows only by doubling a
// side the data leave, never shrinking (so a video's axis does not rescale as it plays).
#include "render/force_axis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using Range = std::array<double, 2>;

TEST(ForceAxis, StartsAtTheExpectedPeakRoundedUpToANiceValue) {
  EXPECT_EQ(render::starting_force_range_N(240.0), (Range{-50.0, 250.0}));  // 1.2 x the 200 N force limit
  EXPECT_EQ(render::starting_force_range_N(200.0), (Range{-40.0, 200.0}));
  EXPECT_EQ(render::starting_force_range_N(201.0), (Range{-50.0, 250.0}));
  EXPECT_EQ(render::starting_force_range_N(1000.0), (Range{-200.0, 1000.0}));
  EXPECT_EQ(render::starting_force_range_N(1001.0), (Range{-400.0, 2000.0}));
  EXPECT_EQ(render::starting_force_range_N(3.7), (Range{-1.0, 5.0}));
  EXPECT_EQ(render::starting_force_range_N(0.0), (Range{-0.2, 1.0}));   // no bucket, no limit: still a range
  EXPECT_EQ(render::starting_force_range_N(-5.0), (Range{-0.2, 1.0}));
}

TEST(ForceAxis, GrowsByDoublingTheSideTheDataLeaveAndNeverShrinks) {
  const Range start{-50.0, 250.0};
  const std::vector<render::ForceSample> inside = {{0.0, 240.0, -45.0}, {1.0, 0.0, 100.0}};
  EXPECT_EQ(render::grow_force_range_N(start, inside), start);

  const std::vector<render::ForceSample> over = {{0.0, 260.0, 10.0}};
  EXPECT_EQ(render::grow_force_range_N(start, over), (Range{-50.0, 500.0}));
  const std::vector<render::ForceSample> far_over = {{0.0, 10.0, 1900.0}};  // 250 -> 500 -> 1000 -> 2000
  EXPECT_EQ(render::grow_force_range_N(start, far_over), (Range{-50.0, 2000.0}));
  const std::vector<render::ForceSample> under = {{0.0, -120.0, 0.0}};
  EXPECT_EQ(render::grow_force_range_N(start, under), (Range{-200.0, 250.0}));

  // grown once, small data later leave it as it is
  const Range grown = render::grow_force_range_N(start, over);
  EXPECT_EQ(render::grow_force_range_N(grown, inside), grown);
  EXPECT_EQ(render::grow_force_range_N(start, {}), start);

  // a side at zero starts from a fifth of the span before doubling
  EXPECT_EQ(render::grow_force_range_N(Range{0.0, 100.0}, under), (Range{-160.0, 100.0}));  // -20 x 2^3
  // non-finite samples are ignored rather than doubling forever
  const std::vector<render::ForceSample> nan = {{0.0, std::nan(""), std::numeric_limits<double>::infinity()}};
  EXPECT_EQ(render::grow_force_range_N(start, nan), start);
}

}  // namespace
