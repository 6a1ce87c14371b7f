// Spikes beyond the model's own transients (model_transients.h): a transient the replicates
// show at the same time is the path's; one no larger than their random ones, or than the
// noise makes, is nothing the instrument did.
#include <gtest/gtest.h>

#include "analysis/model_transients.h"

namespace analysis {
namespace {

using Events = std::vector<Transient>;
constexpr double kNoise_N = 0.5;

// one force component
ModelTransients beyond(const Events& measured, const std::vector<Events>& replicates) {
  const std::vector<Events> m{measured};
  const std::vector<std::vector<Events>> r{replicates};
  const std::vector<double> noise{kNoise_N};
  return transients_beyond_model(m, r, noise);
}

TEST(ModelTransients, APathTransientThatEveryReplicateShowsIsNotASpike) {
  // a 25 N kink at 4.70 s in every run, and in the measurement (scaled by a gain, 1.3x)
  const ModelTransients m = beyond({{4.705, -32.0}}, {{{4.70, -25.0}}, {{4.70, -24.0}}, {{4.71, -27.0}}});
  EXPECT_EQ(m.beyond_model, 0u);
  EXPECT_EQ(m.largest_random_transient_N, 0.0) << "a coinciding transient is no random one";
}

TEST(ModelTransients, SpikesLargerThanEveryRandomTransientAreCounted) {
  // random grain knocks in the replicates up to 12.8 N; the measurement: two 50 N spikes,
  // one 10 N knock of its own pile
  const Events measured{{2.31, -47.0}, {5.31, 10.0}, {6.36, 56.0}};
  const ModelTransients m = beyond(measured, {{{0.93, 7.3}, {3.44, 5.6}}, {{2.60, 12.8}}, {{1.80, -10.7}}});
  EXPECT_DOUBLE_EQ(m.largest_random_transient_N, 12.8);
  EXPECT_EQ(m.beyond_model, 2u);
  // the same spikes where a replicate has a knock at that time: the model could have made them
  EXPECT_EQ(beyond(measured, {{{2.31, 3.0}, {2.60, 12.8}}, {{6.35, -4.0}}}).beyond_model, 0u);
}

TEST(ModelTransients, TheLargestRandomTransientOfAnyComponentIsTheBar) {
  // the lateral force's knocks are small (7.5 N) and a measured 11 N one of its own pile exceeds
  // them; the vertical force's reach 17.4 N: against that, it is nothing remarkable
  const std::vector<Events> measured{{{3.36, -11.0}}, {}};
  const std::vector<std::vector<Events>> replicates{{{{2.16, 7.5}}, {}}, {{{4.55, 17.4}}, {}}};
  const std::vector<double> noise{kNoise_N, kNoise_N};
  const ModelTransients m = transients_beyond_model(measured, replicates, noise);
  EXPECT_DOUBLE_EQ(m.largest_random_transient_N, 17.4);
  EXPECT_EQ(m.beyond_model, 0u);
}

TEST(ModelTransients, TheMeasurementsNoiseIsNoSpike) {
  // noise-free replicates; the measurement's Hampel filter touched two noise samples (4 sigma)
  EXPECT_EQ(beyond({{1.0, 4.0 * kNoise_N}, {2.0, -4.2 * kNoise_N}}, {{}, {}}).beyond_model, 0u);
  EXPECT_EQ(beyond({{1.0, 6.0 * kNoise_N}, {2.0, -8.0 * kNoise_N}}, {{}, {}}).beyond_model, 2u);
}

TEST(ModelTransients, NeighbouringReplacedSamplesAreOneEventOfTheirLargestSize) {
  std::vector<double> t, v;
  for (int i = 0; i < 200; ++i) t.push_back(0.01 * i), v.push_back(3.0);  // a steady force: nothing to replace
  v[120] += 40.0;
  v[60] -= 8.0, v[61] -= 11.0;  // a knock over two samples
  HampelOptions options;
  options.min_scale_N = kNoise_N;
  const Events found = transients(t, v, hampel_filter(v, options));
  ASSERT_EQ(found.size(), 2u);
  EXPECT_DOUBLE_EQ(found[0].time_s, 0.61);
  EXPECT_NEAR(found[0].size_N, -11.0, 1e-12);
  EXPECT_DOUBLE_EQ(found[1].time_s, 1.2);
  EXPECT_NEAR(found[1].size_N, 40.0, 1e-12);
}

}  // namespace
}  // namespace analysis
