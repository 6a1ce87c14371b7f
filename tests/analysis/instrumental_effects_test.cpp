// The instrumental effects do exactly what their names say.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/instrumental_effects.h"
#include "analysis/robust_statistics.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

const Record kDig = testing::SyntheticDig{}.make();

TEST(InstrumentalEffects, OffsetAndGainAreExact) {
  const Record offset = instrumental::sensor_offset(kDig, {3.0, -2.0, 0.0});
  const Record scaled = instrumental::sensor_gain(kDig, 1.1);
  for (std::size_t i = 0; i < kDig.size(); i += 97) {
    EXPECT_DOUBLE_EQ(offset.force(Component::horizontal)[i], kDig.force(Component::horizontal)[i] + 3.0);
    EXPECT_DOUBLE_EQ(offset.force(Component::vertical)[i], kDig.force(Component::vertical)[i] - 2.0);
    EXPECT_DOUBLE_EQ(scaled.force(Component::vertical)[i], 1.1 * kDig.force(Component::vertical)[i]);
  }
  EXPECT_EQ(offset.x_m, kDig.x_m) << "the trajectory is untouched";
  EXPECT_FALSE(offset.has(Component::lateral)) << "no lateral series is invented";
}

TEST(InstrumentalEffects, LagOfWholeSamplesShiftsTheForceOnly) {
  const Record lagged = instrumental::time_lag(kDig, 0.05);  // 5 samples at 100 Hz
  for (std::size_t i = 5; i < kDig.size(); i += 13)
    EXPECT_NEAR(lagged.force(Component::horizontal)[i], kDig.force(Component::horizontal)[i - 5], 1e-9);
  EXPECT_EQ(lagged.pitch_deg, kDig.pitch_deg);
  EXPECT_EQ(lagged.time_s, kDig.time_s);
}

TEST(InstrumentalEffects, FractionalLagInterpolatesLinearly) {
  Record ramp;
  for (int i = 0; i < 50; ++i) {
    ramp.time_s.push_back(0.01 * i);
    ramp.force(Component::horizontal).push_back(100.0 * 0.01 * i);  // 100 N/s
    ramp.force(Component::vertical).push_back(0.0);
  }
  const Record lagged = instrumental::time_lag(ramp, 0.0237);
  for (std::size_t i = 3; i < 50; ++i)
    EXPECT_NEAR(lagged.force(Component::horizontal)[i], 100.0 * (ramp.time_s[i] - 0.0237), 1e-9);
}

TEST(InstrumentalEffects, SpikesAreSeededAndWhereTheySay) {
  std::vector<std::size_t> positions;
  const Record spiked = instrumental::spikes(kDig, {6, 50.0, 2, 42}, &positions);
  ASSERT_EQ(positions.size(), 6u);
  std::size_t changed = 0;
  for (Component c : kDig.components())
    for (std::size_t i = 0; i < kDig.size(); ++i)
      if (spiked.force(c)[i] != kDig.force(c)[i]) {
        ++changed;
        const double size = std::abs(spiked.force(c)[i] - kDig.force(c)[i]);
        EXPECT_GE(size, 25.0 - 1e-9);
        EXPECT_LE(size, 100.0 + 1e-9) << "at most two overlapping spikes";
      }
  EXPECT_LE(changed, 12u);
  EXPECT_GE(changed, 2u);
  // same seed, same spikes; another seed, other places
  std::vector<std::size_t> again, other;
  instrumental::spikes(kDig, {6, 50.0, 2, 42}, &again);
  instrumental::spikes(kDig, {6, 50.0, 2, 43}, &other);
  EXPECT_EQ(again, positions);
  EXPECT_NE(other, positions);
}

TEST(InstrumentalEffects, NoiseHasTheRequestedSigma) {
  const Record noisy = instrumental::sensor_noise(kDig, 2.0, 9);
  std::vector<double> difference;
  for (std::size_t i = 0; i < kDig.size(); ++i)
    difference.push_back(noisy.force(Component::vertical)[i] - kDig.force(Component::vertical)[i]);
  double squares = 0.0;
  for (double d : difference) squares += d * d;
  // 1701 samples: the sample std scatters by sigma/sqrt(2n) = 1.7 %; 7 % is four of those
  EXPECT_NEAR(std::sqrt(squares / static_cast<double>(difference.size())), 2.0, 0.14);
  EXPECT_NEAR(mean(difference), 0.0, 4 * 2.0 / std::sqrt(1701.0));
}

}  // namespace
}  // namespace analysis
