// Spikes beyond the model's own transients (model_transients.h): a transient the replicates
// show at the same time is the path's; one no larger than their random ones, or than the
// noise makes, is nothing the instrument did.
#include <gtest/gtest.h>

#include "analysis/model_transients.h"

namespace analysis {
namespace {

constexpr double kNoise_N = 0.5;

TEST(ModelTransients, APathTransientThatEveryReplicateShowsIsNotASpike) {
  // a 25 N kink at 4.70 s in every run, and in the measurement (scaled by a gain, 1.3x)
  const std::vector<Transient> measured{{4.705, -32.0}};
  const std::vector<std::vector<Transient>> replicates{{{4.70, -25.0}}, {{4.70, -24.0}}, {{4.71, -27.0}}};
  const ModelTransients m = transients_beyond_model(measured, replicates, kNoise_N);
  EXPECT_EQ(m.beyond_model, 0u);
  EXPECT_EQ(m.largest_random_transient_N, 0.0) << "a coinciding transient is no random one";
}

TEST(ModelTransients, SpikesLargerThanEveryRandomTransientAreCounted) {
  // random grain knocks in the replicates up to 12.8 N; the measurement: two 50 N spikes,
  // one 10 N knock of its own pile
  const std::vector<std::vector<Transient>> replicates{{{0.93, 7.3}, {3.44, 5.6}}, {{2.60, 12.8}}, {{1.80, -10.7}}};
  const std::vector<Transient> measured{{2.31, -47.0}, {5.31, 10.0}, {6.36, 56.0}};
  const ModelTransients m = transients_beyond_model(measured, replicates, kNoise_N);
  EXPECT_DOUBLE_EQ(m.largest_random_transient_N, 12.8);
  EXPECT_EQ(m.beyond_model, 2u);
  // the same spikes where a replicate has a knock at that time: the model could have made them
  const std::vector<std::vector<Transient>> knocked{{{2.31, 3.0}, {2.60, 12.8}}, {{6.35, -4.0}}};
  EXPECT_EQ(transients_beyond_model(measured, knocked, kNoise_N).beyond_model, 0u);
}

TEST(ModelTransients, TheMeasurementsNoiseIsNoSpike) {
  // noise-free replicates; the measurement's Hampel filter touched two noise samples (4 sigma)
  const std::vector<std::vector<Transient>> quiet{{}, {}};
  const std::vector<Transient> noise{{1.0, 4.0 * kNoise_N}, {2.0, -4.2 * kNoise_N}};
  EXPECT_EQ(transients_beyond_model(noise, quiet, kNoise_N).beyond_model, 0u);
  const std::vector<Transient> spikes{{1.0, 6.0 * kNoise_N}, {2.0, -8.0 * kNoise_N}};
  EXPECT_EQ(transients_beyond_model(spikes, quiet, kNoise_N).beyond_model, 2u);
}

TEST(ModelTransients, TransientsAreTheSamplesTheFilterReplaces) {
  std::vector<double> t, v;
  for (int i = 0; i < 200; ++i) t.push_back(0.01 * i), v.push_back(3.0);  // a steady force: nothing to replace
  v[120] += 40.0;
  HampelOptions options;
  options.min_scale_N = kNoise_N;
  const std::vector<Transient> found = transients(t, v, options);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_DOUBLE_EQ(found.front().time_s, 1.2);
  EXPECT_NEAR(found.front().size_N, 40.0, 1e-9);
}

}  // namespace
}  // namespace analysis
