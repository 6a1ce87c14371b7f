// Sample weights from the replicates' scatter, and the weighted fit they allow: an offset
// hidden under a dig's chaos but plain while the bucket is in the air.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/comparison.h"
#include "analysis/instrumental_fit.h"
#include "analysis/sample_weights.h"

namespace analysis {
namespace {

constexpr std::size_t kSamples = 400;  // 4 s at 100 Hz: 2 s in the air, then 2 s of digging

// one realisation: zero while in the air, then a smooth push plus chaos of chaos_N (AR(1), 0.1 s)
Record realisation(std::mt19937_64& rng, double chaos_N) {
  std::normal_distribution<double> unit(0.0, 1.0);
  Record r;
  double ar = 0.0;
  const double a = std::exp(-0.01 / 0.1);
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    r.time_s.push_back(t);
    ar = a * ar + std::sqrt(1.0 - a * a) * chaos_N * unit(rng);
    const bool digging = t >= 2.0;
    r.force_N[0].push_back(digging ? 100.0 * (t - 2.0) + ar : 0.0);
    r.force_N[1].push_back(digging ? -50.0 * (t - 2.0) + 0.7 * ar : 0.0);
  }
  return r;
}

AlignedComparison case_with_offset(std::mt19937_64& rng, double offset_N, double noise_N) {
  AlignedComparison a;
  for (int k = 0; k < 6; ++k) a.replicates.push_back(realisation(rng, 20.0));
  a.band = band_from_replicates(a.replicates);
  a.measured = realisation(rng, 20.0);
  std::normal_distribution<double> noise(0.0, noise_N);
  for (std::size_t i = 0; i < kSamples; ++i) {
    a.measured.force_N[0][i] += noise(rng) + offset_N;
    a.measured.force_N[1][i] += noise(rng) + offset_N;
  }
  a.noise_sigma_N = {noise_N, noise_N, 0.0};
  return a;
}

TEST(SampleWeights, FollowTheRunsScatterAndTheNoise) {
  std::mt19937_64 rng(5);
  const AlignedComparison a = case_with_offset(rng, 0.0, 0.5);
  const SampleWeights w = sample_weights(a);
  ASSERT_EQ(w[0].size(), kSamples);
  double mean = 0.0;
  for (const auto& c : {w[0], w[1]})
    for (double x : c) mean += x / (2.0 * kSamples);
  EXPECT_NEAR(mean, 1.0, 1e-12);
  // in the air the runs agree: only the noise (0.5 N); digging: ~20 N of chaos
  const double ratio = w[0][50] / w[0][350];
  EXPECT_GT(ratio, 0.3 * (20.0 * 20.0) / (0.5 * 0.5)) << ratio;
  EXPECT_LT(ratio, 3.0 * (20.0 * 20.0) / (0.5 * 0.5)) << ratio;
  // one run: no scatter known, every sample the same
  AlignedComparison single = a;
  single.replicates.resize(1);
  EXPECT_TRUE(sample_weights(single)[0].empty());
}

TEST(SampleWeights, PinAnOffsetTheDigsChaosHides) {
  std::mt19937_64 rng(17);
  int weighted_hits = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const AlignedComparison a = case_with_offset(rng, 3.0, 0.5);
    const SampleWeights w = sample_weights(a);
    InstrumentalFitOptions o;
    o.fit_gain = o.fit_lag = false;
    const InstrumentalFit plain = fit_instrumental(a.band.centre_record(), a.measured, o);
    o.weights = &w;
    const InstrumentalFit weighted = fit_instrumental(a.band.centre_record(), a.measured, o);
    const FittedValue& p = plain.offset_N[0];
    const FittedValue& q = weighted.offset_N[0];
    // the weighted estimate is many times sharper, and its stated sigma honest
    EXPECT_LT(q.sigma, 0.2 * p.sigma) << trial;
    weighted_hits += std::abs(q.value - 3.0) < 2.0 * q.sigma;
  }
  EXPECT_GE(weighted_hits, 16) << "of 20 within 2 sigma (95 % expected)";
}

}  // namespace
}  // namespace analysis

namespace analysis {
namespace {

// AR(1) chaos of lag-1 correlation rho while digging (second half), white noise in the air:
// an offset's inflation comes from the air, a gain's from the dig
TEST(CorrelationInflation, FollowsTheSamplesAParameterLearnsFrom) {
  constexpr std::size_t n = 400;
  constexpr double rho = 0.9;
  ChaosProfile chaos;
  SampleWeights w;
  std::array<std::vector<double>, 3> offset, gain;
  for (std::size_t i = 0; i < n; ++i) {
    const bool digging = i >= n / 2;
    const double v = digging ? 400.0 : 0.25;  // N^2
    chaos.variance[0].push_back(v);
    chaos.lag1_covariance[0].push_back(digging && i > n / 2 ? rho * v : 0.0);
    w[0].push_back(1.0 / v);
    offset[0].push_back(1.0);
    gain[0].push_back(digging ? 50.0 : 0.0);  // the force it scales
  }
  std::vector<std::size_t> samples(n);
  for (std::size_t i = 0; i < n; ++i) samples[i] = i;
  const double white = correlation_inflation(chaos, w, offset, samples);
  const double correlated = correlation_inflation(chaos, w, gain, samples);
  // the dig's 200 samples have 199 lag-1 pairs: rho seen = 0.9 x 199/200
  const double seen = rho * (n / 2 - 1) / (n / 2);
  EXPECT_NEAR(correlated, (1.0 + seen) / (1.0 - seen), 1e-9);
  EXPECT_LT(white, 0.6 * (1.0 + rho) / (1.0 - rho)) << "the air's samples weigh as much as the dig's";
}

}  // namespace
}  // namespace analysis
