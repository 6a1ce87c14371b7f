// The preprocessing pipeline: despike, time zero at contact, resample, each logged.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/instrumental_effects.h"
#include "analysis/preprocessing.h"
#include "analysis/resampling.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

TEST(Preprocessing, DespikesShiftsAndResamplesWithALog) {
  testing::SyntheticDig dig;
  dig.contact_s = 2.345;
  const Record clean = dig.make();
  Record measured = instrumental::sensor_noise(clean, 1.0, 21);
  std::vector<std::size_t> positions;
  // one-sample spikes of 50-100 N, as from the hydraulics
  measured = instrumental::spikes(measured, {8, 100.0, 1, 4}, &positions);

  // the simulation records at 100 Hz from -1 s to 20 s after contact, offset by half a sample
  std::vector<double> simulation_times_s;
  for (int i = 0; i <= 2100; ++i) simulation_times_s.push_back(-1.0 + 0.005 + 0.01 * i);

  const PreprocessResult result = preprocess(measured, {}, simulation_times_s);
  ASSERT_EQ(result.log.steps.size(), 3u);
  EXPECT_EQ(result.log.steps[0].name, "spike removal");
  EXPECT_GE(result.log.steps[0].samples_affected, positions.size() - 1) << "two spikes may share a window";
  EXPECT_EQ(result.log.steps[1].name, "time zero at first contact");
  EXPECT_EQ(result.log.steps[2].name, "resampling");
  ASSERT_TRUE(result.contact.has_value());
  EXPECT_NEAR(result.contact->time_s, dig.contact_s, 0.02);
  EXPECT_NEAR(result.noise_sigma_N[0], 1.0, 0.15);

  // targets past the end of the measurement (15 s after contact) are left out, and said so
  const Record& r = result.record;
  EXPECT_LT(r.size(), simulation_times_s.size());
  EXPECT_NE(result.log.steps[2].description.find("left out"), std::string::npos);
  EXPECT_GE(r.time_s.front(), -1.0);
  // resampled on the shifted clock: compare with the clean force at t + contact
  double worst_N = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double truth =
        interpolate_linear(clean.time_s, clean.force(Component::horizontal), r.time_s[i] + result.contact->time_s);
    worst_N = std::max(worst_N, std::abs(r.force(Component::horizontal)[i] - truth));
  }
  // noise 1 N (4.5 sigma over ~1500 samples) plus the contact-time error
  // (<= 0.02 s x 60 N/s = 1.2 N on the ramp)
  EXPECT_LT(worst_N, 6.0);
}

TEST(Preprocessing, LogReadsLikeSentences) {
  testing::SyntheticDig dig;
  const PreprocessResult result = preprocess(instrumental::sensor_noise(dig.make(), 1.0, 2));
  const std::string text = result.log.to_string();
  EXPECT_NE(text.find("spike removal: fx: "), std::string::npos) << text;
  EXPECT_NE(text.find("first contact at "), std::string::npos) << text;
}

}  // namespace
}  // namespace analysis
