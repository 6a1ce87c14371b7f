// Putting a run on the measurement's clock by the bucket's path (prescribed paths) and
// falling back to the force contact when the paths differ.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/aligned_comparison.h"
#include "analysis/path_alignment.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

// the same path on another clock: the record starts shift_s later in its own time
Record shifted_clock(const Record& r, double shift_s) {
  Record out = r;
  for (double& t : out.time_s) t += shift_s;
  return out;
}

TEST(PathAlignment, RecoversTheClockShiftOfTheSamePath) {
  testing::SyntheticDig dig;
  const Record measured = dig.make();
  for (double shift : {0.37, -0.52, 0.004}) {
    const std::optional<PathShift> s = best_path_shift(measured, shifted_clock(measured, shift), 0.0);
    ASSERT_TRUE(s.has_value());
    // off the 0.01 s sampling grid: the golden refinement must find it, not the scan
    EXPECT_NEAR(s->shift_s, shift, 1e-4) << shift;
    EXPECT_LT(s->rms_m, 1e-5);
  }
}

TEST(PathAlignment, AnotherPathDoesNotOverlay) {
  testing::SyntheticDig a, b;
  b.push_rate_m_s = 0.06;  // an operator who pushed faster
  const std::optional<PathShift> s = best_path_shift(a.make(), b.make(), 0.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_GT(s->rms_m, AlignmentOptions{}.path_tolerance_m);
}

TEST(PathAlignment, NoShiftForAStillOrMissingPath) {
  testing::SyntheticDig dig;
  Record still = dig.make();
  for (double& x : still.x_m) x = 0.1;
  for (double& z : still.z_m) z = 0.04;
  for (double& p : still.pitch_deg) p = 0.0;
  EXPECT_FALSE(best_path_shift(still, dig.make(), 0.0).has_value());
  Record forces_only = dig.make();
  forces_only.x_m.clear(), forces_only.z_m.clear(), forces_only.pitch_deg.clear();
  EXPECT_FALSE(best_path_shift(dig.make(), forces_only, 0.0).has_value());
}

// A run on another pile touches later along the same path: the force contact would put
// the two contacts together, the path puts the two paths together (the run's forces
// then start 0.3 s late on the measured clock, as the pile says).
TEST(PathAlignment, SamePathAlignsByThePathNotByTheContact) {
  testing::SyntheticDig measured_dig;
  Record measured = measured_dig.make();
  for (double& t : measured.time_s) t -= measured_dig.contact_s;  // preprocessed: time 0 at contact
  testing::SyntheticDig later = measured_dig;
  later.contact_s += 0.3;  // forces start 0.3 s later ...
  Record run = later.make();
  run.x_m = measured_dig.make().x_m;  // ... on the same path
  run.z_m = measured_dig.make().z_m;
  run.pitch_deg = measured_dig.make().pitch_deg;
  run.time_s.resize(run.x_m.size());
  for (Component c : run.components()) run.force(c).resize(run.x_m.size());
  const AlignedRun aligned = align_simulation(measured, run, AlignmentOptions{});
  EXPECT_TRUE(aligned.by_path) << aligned.note;
  EXPECT_NEAR(aligned.record.time_s.front(), measured.time_s.front(), 1e-4) << aligned.note;

  AlignmentOptions by_contact;
  by_contact.align_by_path = false;
  const AlignedRun contact = align_simulation(measured, run, by_contact);
  EXPECT_FALSE(contact.by_path) << contact.note;
  EXPECT_NEAR(contact.record.time_s.front(), measured.time_s.front() - 0.3, 0.02) << contact.note;
}

TEST(PathAlignment, AnotherPathFallsBackToTheContact) {
  testing::SyntheticDig measured_dig;
  Record measured = measured_dig.make();
  for (double& t : measured.time_s) t -= measured_dig.contact_s;
  testing::SyntheticDig faster = measured_dig;
  faster.push_rate_m_s = 0.07;
  const AlignedRun run = align_simulation(measured, faster.make(), AlignmentOptions{});
  EXPECT_FALSE(run.by_path);
  EXPECT_NE(run.note.find("not by the path"), std::string::npos) << run.note;
  EXPECT_NE(run.note.find("contact detector"), std::string::npos) << run.note;
}

}  // namespace
}  // namespace analysis
