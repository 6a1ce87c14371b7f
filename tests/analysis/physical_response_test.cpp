// Where a screening probes next when its fit lands at the edge of what it learnt.
#include <gtest/gtest.h>

#include <vector>

#include "analysis/physical_response.h"

namespace analysis {
namespace {

// interface_friction: probes at 25 and 45 deg about the model's 35, range 5-50 deg
const std::vector<double> kFriction{25.0, 35.0, 45.0};

TEST(NextProbeOutward, AFitInTheOuterHalfOfTheLastIntervalProbesOneStepFurther) {
  EXPECT_EQ(next_probe_outward(kFriction, 26.5, 5.0, 50.0), 15.0);  // the small dig's six records
  EXPECT_EQ(next_probe_outward(kFriction, 12.0, 5.0, 50.0), 15.0);  // beyond the probes: one step at a time
  EXPECT_EQ(next_probe_outward(kFriction, 41.0, 5.0, 50.0), 50.0);  // 55, clamped to the range
}

TEST(NextProbeOutward, AFitInsideOrAtTheRangesLimitProbesNothing) {
  EXPECT_FALSE(next_probe_outward(kFriction, 30.5, 5.0, 50.0).has_value());
  EXPECT_FALSE(next_probe_outward(kFriction, 39.0, 5.0, 50.0).has_value());
  const std::vector<double> at_limit{5.0, 15.0, 25.0, 35.0};
  EXPECT_FALSE(next_probe_outward(at_limit, 6.0, 5.0, 50.0).has_value());
  const std::vector<double> one{35.0};
  EXPECT_FALSE(next_probe_outward(one, 10.0, 5.0, 50.0).has_value());
}

// the step is that of the end's own interval: uneven probes (a relative effect's 0.7, 1, 1.3
// after an extension to 0.4) keep stepping by it
TEST(NextProbeOutward, StepsByTheOutermostInterval) {
  const std::vector<double> size{0.4, 0.7, 1.0, 1.3};
  const std::optional<double> next = next_probe_outward(size, 0.5, 0.3, 1.5);
  ASSERT_TRUE(next.has_value());
  EXPECT_DOUBLE_EQ(*next, 0.3);  // 0.1, clamped to the range's 0.3
  EXPECT_DOUBLE_EQ(next_probe_outward(size, 1.2, 0.3, 1.5).value(), 1.5);
}

}  // namespace
}  // namespace analysis
