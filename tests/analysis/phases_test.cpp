// Phases recovered from a synthetic trajectory with known boundaries.
#include <gtest/gtest.h>

#include "analysis/phases.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

// Boundaries are known to the sample; the tolerances are the mechanisms'
// own delays: contact by the 5 N threshold at 60 N/s (<= 0.1 s, +1 sample), the
// lift by the +-0.1 s rate window (its centre is half a window early at most),
// separation where fx falls below 5 N while falling at 33 N/s (<= 0.15 s).
TEST(Phases, RecoveredOnASyntheticDig) {
  testing::SyntheticDig dig;
  Record r = dig.make();
  testing::add_force_noise(r, 0.5, 17);
  const PhaseSegmentation phases = find_phases(r);
  ASSERT_EQ(phases.intervals.size(), 4u);
  const PhaseInterval* penetration = phases.find(Phase::penetration);
  const PhaseInterval* lift = phases.find(Phase::rotate_and_lift);
  const PhaseInterval* separated = phases.find(Phase::separated);
  ASSERT_TRUE(penetration && lift && separated);
  EXPECT_NEAR(penetration->begin_s, dig.contact_s + 0.05, 0.07);
  EXPECT_NEAR(lift->begin_s, dig.lift_start_s(), 0.11);
  EXPECT_NEAR(separated->begin_s, dig.separation_s() - 0.08, 0.08);
  EXPECT_EQ(phases.labels.front(), Phase::approach);
  EXPECT_EQ(phases.labels.back(), Phase::separated);
  EXPECT_EQ(phases.labels.size(), r.size());
}

TEST(Phases, RisingBucketGoesStraightToRotateAndLift) {
  // series 4 and 6 of the paper: the bucket moves up throughout contact
  testing::SyntheticDig dig;
  Record r = dig.make();
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r.time_s[i] >= dig.contact_s) r.z_m[i] += 0.06 * (r.time_s[i] - dig.contact_s);  // 0.06 > 0.05 m/s forward
  const PhaseSegmentation phases = find_phases(r);
  EXPECT_EQ(phases.find(Phase::penetration), nullptr);
  ASSERT_NE(phases.find(Phase::rotate_and_lift), nullptr);
}

TEST(Phases, BriefPitchCorrectionIsNotAPhaseChange) {
  testing::SyntheticDig dig;
  Record r = dig.make();
  // a 0.2 s, 4 deg wiggle during the push (20 deg/s, but shorter than 0.3 s)
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double u = (r.time_s[i] - 4.0) / 0.2;
    if (u > 0.0 && u < 1.0) r.pitch_deg[i] += 4.0 * std::sin(std::numbers::pi * u);
  }
  const PhaseSegmentation phases = find_phases(r);
  ASSERT_NE(phases.find(Phase::rotate_and_lift), nullptr);
  EXPECT_NEAR(phases.find(Phase::rotate_and_lift)->begin_s, dig.lift_start_s(), 0.11);
}

TEST(Phases, NoContactIsAllApproach) {
  testing::SyntheticDig dig;
  Record r = dig.make();
  for (Component c : r.components()) std::fill(r.force(c).begin(), r.force(c).end(), 0.0);
  const PhaseSegmentation phases = find_phases(r);
  ASSERT_EQ(phases.intervals.size(), 1u);
  EXPECT_EQ(phases.intervals[0].phase, Phase::approach);
}

}  // namespace
}  // namespace analysis
