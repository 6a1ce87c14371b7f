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

// the share of trials in which mean(K new draws) - mean(n replicates) lies within the half-width,
// the new draws with their own scatter; `own_scatter` false: the half-width is not told it
double coverage_of_a_difference_of_means(std::size_t n, double replicate_sigma, std::size_t k, double new_sigma,
                                         bool own_scatter, double coverage, int trials, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  int inside = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> replicates(n), records(k);
    for (double& v : replicates) v = 40.0 + replicate_sigma * unit(rng);
    for (double& v : records) v = 40.0 + new_sigma * unit(rng);
    double difference = 0.0;
    for (double v : records) difference += v / static_cast<double>(k);
    for (double v : replicates) difference -= v / static_cast<double>(n);
    const double h =
        mean_difference_half_width(replicates, own_scatter ? std::span<const double>(records) : std::span<const double>(),
                                   k, coverage);
    inside += std::abs(difference) <= h;
  }
  return static_cast<double>(inside) / trials;
}

// a series' phase mean against the runs': the records' own scatter (Welch) holds the difference
// as often as asked, whether the rig's piles scatter less than the model's (the paper's case on
// small-dig-through: 77 against 231 N), as much, or more
TEST(MeanDifference, HoldsTheDifferenceOfMeansAsOftenAsAskedWithTheRecordsOwnScatter) {
  std::mt19937_64 rng(2028);
  constexpr int kTrials = 40000;  // binomial std of the share: 0.001 at 0.95, 0.0003 at 0.997
  for (double coverage : {0.95, 0.997})
    for (double new_sigma : {1.0, 3.0, 6.0}) {
      const double held = coverage_of_a_difference_of_means(10, 3.0, 10, new_sigma, true, coverage, kTrials, rng);
      // Welch-Satterthwaite is an approximation: within 0.006 of the asked coverage at 0.95,
      // 0.002 at 0.997 (5-7 binomial std)
      EXPECT_NEAR(held, coverage, coverage < 0.99 ? 0.006 : 0.002) << "records' sigma " << new_sigma;
    }
  // records that scatter a third as much as the runs: the runs' scatter standing for theirs
  // misses less than half as often as asked (0.985 measured): too wide a gate, under which the
  // paper's case on a series is not seen
  EXPECT_GT(coverage_of_a_difference_of_means(10, 3.0, 10, 1.0, false, 0.95, kTrials, rng), 0.975);
}

// fewer than three records: the runs' scatter stands for theirs, the prediction band's factor
TEST(MeanDifference, WithoutTheRecordsScatterIsThePredictionFactorTimesTheRunsStd) {
  const std::vector<double> runs = {1.0, 2.0, 3.0};  // sample std 1
  const std::vector<double> two_records = {10.0, 30.0};
  EXPECT_DOUBLE_EQ(mean_difference_half_width(runs, {}, 1, 0.95), prediction_factor(3, 0.95, 1));
  EXPECT_DOUBLE_EQ(mean_difference_half_width(runs, two_records, 2, 0.95), prediction_factor(3, 0.95, 2));
  EXPECT_THROW(mean_difference_half_width(std::vector<double>{1.0}, {}, 1, 0.95), std::invalid_argument);
  EXPECT_THROW(mean_difference_half_width(runs, {}, 1, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace analysis
