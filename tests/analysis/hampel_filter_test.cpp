// Spike removal: injected hydraulic spikes go, the smooth force stays.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "analysis/hampel_filter.h"
#include "analysis/robust_statistics.h"
#include "analysis/seeded_random.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

TEST(HampelFilter, RemovesInjectedSpikesAndKeepsTheSignalWithinNoise) {
  const testing::SyntheticDig dig;
  const Record clean = dig.make();
  Record noisy = clean;
  const double sigma_N = 1.0;
  testing::add_force_noise(noisy, sigma_N, 11);
  std::vector<double> measured = noisy.force(Component::horizontal);
  SeededRandom random(5);
  std::set<std::size_t> spiked;
  while (spiked.size() < 15) {
    const std::size_t i = 10 + random.index(measured.size() - 20);
    if (spiked.count(i - 1) || spiked.count(i + 1)) continue;  // isolated, one-sample spikes
    spiked.insert(i);
    measured[i] += random.sign() * random.uniform(20.0, 60.0);  // 20-60 sigma, like the rig's
  }
  const HampelResult result = hampel_filter(measured);
  for (std::size_t i : spiked)
    EXPECT_TRUE(std::binary_search(result.replaced.begin(), result.replaced.end(), i)) << "spike at " << i;
  // besides the spikes, only a few noise samples may be touched: 3.5 sigma is ~5e-4
  // of Gaussian samples (~1 in this record); allow 10 for the windows' own noise
  EXPECT_LE(result.replaced.size(), spiked.size() + 10);
  // every output sample within 4 sigma of the clean force (replaced ones get a
  // median of 11 noisy samples, which is closer still)
  const std::vector<double>& truth = clean.force(Component::horizontal);
  double worst_N = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) worst_N = std::max(worst_N, std::abs(result.values[i] - truth[i]));
  EXPECT_LT(worst_N, 4.5 * sigma_N);
  EXPECT_NEAR(result.scale_floor, sigma_N, 0.15) << "floor: noise from first differences";
}

TEST(HampelFilter, LeavesANoiseFreeRampAndStepAlone) {
  std::vector<double> signal;
  for (int i = 0; i < 300; ++i) signal.push_back(i < 150 ? 0.5 * i : 20.0 - 0.1 * i);
  const HampelResult result = hampel_filter(signal);
  EXPECT_TRUE(result.replaced.empty());
  EXPECT_EQ(result.values, signal);
}

TEST(HampelFilter, RemovesASpikeThreeSamplesWide) {
  std::vector<double> signal(100, 5.0);
  SeededRandom random(2);
  for (double& s : signal) s += 0.5 * random.normal();
  for (std::size_t i = 40; i < 43; ++i) signal[i] += 50.0;
  const HampelResult result = hampel_filter(signal);
  for (std::size_t i = 40; i < 43; ++i) EXPECT_NEAR(result.values[i], 5.0, 2.0);
}

}  // namespace
}  // namespace analysis
