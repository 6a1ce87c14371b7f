// The replicates' prediction band: checked by Monte Carlo, not by the formula it uses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis/comparison.h"
#include "analysis/prediction_band.h"

namespace analysis {
namespace {

// the share of trials in which one more Gaussian draw (the mean of new_draws more) lies within
// centre +- half-width of a band made from n draws by band_from_replicates (records of one sample)
double coverage_of_next_draw(std::size_t n, BandKind kind, int trials, std::mt19937_64& rng,
                             std::size_t new_draws = 1) {
  std::normal_distribution<double> pile(100.0, 7.0);  // N: any mean and scatter
  int inside = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<Record> replicates(n);
    for (Record& r : replicates) {
      r.time_s = {0.0};
      r.force_N[0] = {pile(rng)};
      r.force_N[1] = {0.0};
    }
    const ScatterBand band = band_from_replicates(replicates, kind, 2.0, new_draws);
    double next = 0.0;
    for (std::size_t k = 0; k < new_draws; ++k) next += pile(rng) / static_cast<double>(new_draws);
    inside += std::abs(next - band.centre_N[0][0]) <= band.half_width_N[0][0];
  }
  return static_cast<double>(inside) / trials;
}

TEST(PredictionBand, HoldsTheNextRealisationAsOftenAsTwoSigmaHoldAGaussianDraw) {
  std::mt19937_64 rng(2026);
  constexpr int kTrials = 40000;  // binomial std of the share: 0.001
  const double target = gaussian_coverage(2.0);
  EXPECT_NEAR(target, 0.9545, 1e-4);
  for (std::size_t n : {2u, 3u, 6u, 12u}) {
    const double prediction = coverage_of_next_draw(n, BandKind::prediction, kTrials, rng);
    EXPECT_NEAR(prediction, target, 0.005) << n << " replicates";  // 5 binomial std
    // mean +- 2 std of the same draws holds far fewer: the reason for the prediction band
    const double plain = coverage_of_next_draw(n, BandKind::mean_std, kTrials, rng);
    EXPECT_LT(plain, target - 0.02) << n << " replicates";
  }
}

// a series of K measured records: their mean is held as often, by a narrower band; the
// one-draw band would hold it far more often (it is too wide for a mean)
TEST(PredictionBand, HoldsTheMeanOfSeveralNewDrawsAsOftenAsTwoSigmaHoldAGaussianDraw) {
  std::mt19937_64 rng(2027);
  constexpr int kTrials = 40000;
  const double target = gaussian_coverage(2.0);
  for (std::size_t n : {3u, 6u})
    for (std::size_t k : {2u, 6u}) {
      EXPECT_NEAR(coverage_of_next_draw(n, BandKind::prediction, kTrials, rng, k), target, 0.005)
          << n << " replicates, mean of " << k;
      EXPECT_LT(prediction_factor(n, target, k), prediction_factor(n, target));
    }
  EXPECT_DOUBLE_EQ(new_draws_variance_factor(6, 6), 1.0 / 3.0);
  EXPECT_THROW(new_draws_variance_factor(6, 0), std::invalid_argument);
}

TEST(PredictionBand, FactorFallsToTheGaussianWidthWithManyReplicates) {
  // 95 %: t tables' t_2(0.975) = 4.303, t_5(0.975) = 2.571, times sqrt(1 + 1/n)
  EXPECT_NEAR(prediction_factor(3, 0.95), 4.303 * std::sqrt(4.0 / 3.0), 2e-3);
  EXPECT_NEAR(prediction_factor(6, 0.95), 2.571 * std::sqrt(7.0 / 6.0), 2e-3);
  EXPECT_NEAR(prediction_factor(100000, gaussian_coverage(2.0)), 2.0, 1e-3);
  EXPECT_GT(prediction_factor(3, 0.9), prediction_factor(4, 0.9));
}

TEST(PredictionBand, RefusesWhatItCannotEstimate) {
  EXPECT_THROW(prediction_factor(1, 0.95), std::invalid_argument);
  EXPECT_THROW(prediction_factor(3, 1.0), std::invalid_argument);
  EXPECT_THROW(gaussian_coverage(0.0), std::invalid_argument);
}

// 1, 2, 3: mean 2, sample std 1, one more draw sqrt(1 + 1/3); a single value has no spread
TEST(PredictionBand, ReplicateSpreadIsTheStdOfOneMoreDraw) {
  const ReplicateSpread s = replicate_spread({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.next_sigma, std::sqrt(4.0 / 3.0));
  EXPECT_DOUBLE_EQ(replicate_spread({5.0}).mean, 5.0);
  EXPECT_EQ(replicate_spread({5.0}).next_sigma, 0.0);
  EXPECT_EQ(replicate_spread({}).mean, 0.0);
  // the mean of three more draws: sqrt(1/3 + 1/3)
  EXPECT_DOUBLE_EQ(replicate_spread({1.0, 2.0, 3.0}, 3).next_sigma, std::sqrt(2.0 / 3.0));
}

}  // namespace
}  // namespace analysis
