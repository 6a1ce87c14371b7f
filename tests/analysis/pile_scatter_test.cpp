// The pile scatter of a fitted parameter: piles that differ by a level for the whole dig
// (one pile holds more gravel), which no lag-1 correlation model sees.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/comparison.h"
#include "analysis/pile_scatter.h"

namespace analysis {
namespace {

constexpr std::size_t kSamples = 300;

// a pile: a push of 100 N/s times (1 + level), level ~ N(0, 0.1) for the whole record,
// plus 0.5 N of white noise
Record pile(std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double level = 0.1 * unit(rng);
  Record r;
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    r.time_s.push_back(t);
    r.force_N[0].push_back(100.0 * t * (1.0 + level) + 0.5 * unit(rng));
    r.force_N[1].push_back(-40.0 * t * (1.0 + level) + 0.5 * unit(rng));
  }
  return r;
}

TEST(PileScatter, AGainFittedToOneMorePileIsAsUncertainAsThePilesDiffer) {
  std::mt19937_64 rng(99);
  int covered_plain = 0, covered = 0;
  constexpr int kTrials = 40;
  double scatter_sum = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    AlignedComparison a;
    for (int k = 0; k < 6; ++k) a.replicates.push_back(pile(rng));
    a.band = band_from_replicates(a.replicates);
    a.measured = pile(rng);  // no gain: any fitted gain is the pile's level
    const Record centre = a.band.centre_record();
    const ModelContext context{&a.measured, &centre, {}, 0.05, 41};
    const ModelFit plain = fit_effect_model(context, {"sensor_gain"});
    const ModelFit fit = fit_with_pile_scatter(a, context, {"sensor_gain"});
    const ParameterEstimate& p = plain.parameters.front();
    const ParameterEstimate& q = fit.parameters.front();
    EXPECT_DOUBLE_EQ(p.value, q.value);
    EXPECT_GE(q.sigma, p.sigma);
    scatter_sum += q.sigma;
    covered_plain += std::abs(p.value - 1.0) < 2.0 * p.sigma;
    covered += std::abs(q.value - 1.0) < 2.0 * q.sigma;
  }
  // the level's 0.1, seen through 6 replicates: the RMS of a leave-one-out estimate
  EXPECT_GT(scatter_sum / kTrials, 0.06);
  EXPECT_LT(scatter_sum / kTrials, 0.16);
  EXPECT_GE(covered, 32) << "of 40 within 2 sigma (95 % expected)";
  EXPECT_LT(covered_plain, 20) << "the fit's own sigma sees only the white noise";
}

TEST(PileScatter, NeedsThreeReplicates) {
  std::mt19937_64 rng(3);
  AlignedComparison a;
  for (int k = 0; k < 2; ++k) a.replicates.push_back(pile(rng));
  a.band = band_from_replicates(a.replicates);
  a.measured = pile(rng);
  const Record centre = a.band.centre_record();
  const ModelContext context{&a.measured, &centre, {}, 0.05, 41};
  EXPECT_TRUE(pile_scatter(a, context, {"sensor_gain"}).empty());
}

}  // namespace
}  // namespace analysis
