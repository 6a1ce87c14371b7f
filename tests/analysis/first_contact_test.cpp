// Time zero at first contact, found from the force record alone.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/aligned_comparison.h"
#include "analysis/first_contact.h"
#include "analysis/seeded_random.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

// Contact at a time off the sample grid, forces rising at ~64 N/s (0.64 N per
// sample) under 1 N of noise per component and a load-cell offset: a plain
// threshold crossing would be ~8 samples late. The hinge fit's own scatter at
// this rise-to-noise ratio is about a third of a sample, so over 100 seeded
// records at least 95 must land within one sample (0.01 s) and none beyond two;
// a biased or threshold-based estimate fails both.
TEST(FirstContact, FoundWithinOneSampleOnNoisyRecords) {
  SeededRandom draw(20240611);
  const int trials = 100;
  int within_one_sample = 0;
  double worst_s = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    testing::SyntheticDig dig;
    dig.contact_s = draw.uniform(1.5, 3.0);
    Record r = dig.make();
    for (double& f : r.force(Component::horizontal)) f += 3.0;  // uncalibrated zero
    testing::add_force_noise(r, 1.0, 1000 + static_cast<std::uint64_t>(trial));
    const FirstContact contact = find_first_contact(r);
    const double error_s = std::abs(contact.time_s - dig.contact_s);
    worst_s = std::max(worst_s, error_s);
    if (error_s <= 1.0 / dig.sampling_rate_Hz) ++within_one_sample;
    EXPECT_LE(error_s, 2.0 / dig.sampling_rate_Hz) << "trial " << trial;
    EXPECT_NEAR(contact.baseline_N[0], 3.0, 0.5) << "baseline is the median of the leading second";
  }
  EXPECT_GE(within_one_sample, 95) << "worst error " << worst_s << " s";
}

TEST(FirstContact, NoiseFreeStepIsExact) {
  testing::SyntheticDig dig;
  dig.horizontal_rise_N_s = 1e4;  // a jump to capacity within one sample
  dig.contact_s = 1.995;  // between samples 199 (no force) and 200 (50 N)
  const FirstContact contact = find_first_contact(dig.make());
  EXPECT_GE(contact.time_s, 1.99);
  EXPECT_LE(contact.time_s, 2.0);
  EXPECT_EQ(contact.index, 200u);
}

TEST(FirstContact, SingleSpikeInTheApproachIsNotContact) {
  testing::SyntheticDig dig;
  Record r = dig.make();
  testing::add_force_noise(r, 1.0, 7);
  r.force(Component::horizontal)[150] += 80.0;  // 1.5 s: before contact at 2 s
  EXPECT_NEAR(find_first_contact(r).time_s, dig.contact_s, 0.01);
}

TEST(FirstContact, RecordWithoutContactIsRejected) {
  testing::SyntheticDig dig;
  Record r = dig.make();
  for (Component c : r.components()) std::fill(r.force(c).begin(), r.force(c).end(), 0.0);
  testing::add_force_noise(r, 1.0, 3);
  EXPECT_THROW(find_first_contact(r), std::invalid_argument);
}

}  // namespace
}  // namespace analysis

// A run starts 0.1 s before its first contact (the bucket is placed just in front of
// the pile), far shorter than the detector's 1 s leading window: re-zeroing it must
// still put time 0 at the rise, not a second away (seen on a real run before the fix:
// the simulation was shifted by -0.95 s and diagnose named a time lag).
TEST(RealignSimulation, ARunThatStartsJustBeforeContactKeepsItsTimeZero) {
  analysis::Record r;
  for (int i = -10; i <= 300; ++i) {
    const double t = 0.01 * i;
    r.time_s.push_back(t);
    r.force(analysis::Component::horizontal).push_back(t > 0 ? 100.0 * t : 0.0);
    r.force(analysis::Component::vertical).push_back(t > 0 ? -50.0 * t : 0.0);
  }
  std::string note;
  const analysis::Record out = analysis::realign_simulation(r, analysis::FirstContactOptions{}, &note);
  const double shift_s = out.time_s.front() - r.time_s.front();
  EXPECT_NEAR(shift_s, 0.0, 0.03) << note;
}
