// The pile scatter of a fitted parameter: piles that differ by a level for the whole dig
// (one pile holds more gravel), which no lag-1 correlation model sees.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <random>

#include "analysis/comparison.h"
#include "analysis/pile_scatter.h"
#include "analysis/sample_weights.h"

namespace analysis {
namespace {

constexpr std::size_t kSamples = 300;

// a pile: a push of 100 N/s times (1 + level), level ~ N(0, level_sd) for the whole record,
// plus 0.5 N of white noise
Record pile(std::mt19937_64& rng, double level_sd = 0.1) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double level = level_sd * unit(rng);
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

// A rig's series: K records of `gain` times a pile of level_sd, plus `offset_N` on the
// vertical force, each on its own pile; the measurement is their mean
AlignedComparison series_case(std::mt19937_64& rng, int replicates, int records, double level_sd, double gain,
                              double offset_N) {
  AlignedComparison a;
  for (int k = 0; k < replicates; ++k) a.replicates.push_back(pile(rng));
  a.band = band_from_replicates(a.replicates);
  for (int k = 0; k < records; ++k) {
    Record r = pile(rng, level_sd);
    for (auto& component : r.force_N)
      for (double& f : component) f *= gain;
    for (double& f : r.force_N[1]) f += offset_N;
    a.measured_series.push_back(std::move(r));
  }
  a.measured_records = a.measured_series.size();
  a.measured = band_from_replicates(a.measured_series, BandKind::mean_std).centre_record();
  return a;
}

double gain_scatter(const AlignedComparison& a) {
  const Record centre = a.band.centre_record();
  const ModelContext context{&a.measured, &centre, {}, 0.05, 41};
  return pile_scatter(a, context, {"sensor_gain"}).front().second;
}

// A gain fitted to the mean of each group of m of the records in turn against the mean of
// the others, by least squares over both components: sum m c / sum c^2 (the oracle of a
// gain-only model); the mean squared distance from 1 over every such group, scaled from "m
// against n - m" to one pile: the variance of one pile's gain
double group_variance(const std::vector<Record>& records, std::size_t m) {
  const std::size_t n = records.size();
  double sum = 0.0, groups = 0.0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    if (static_cast<std::size_t>(std::popcount(mask)) != m) continue;
    double mc = 0.0, cc = 0.0;
    for (std::size_t c = 0; c < 2; ++c)
      for (std::size_t i = 0; i < kSamples; ++i) {
        double in = 0.0, out = 0.0;
        for (std::size_t k = 0; k < n; ++k)
          ((mask >> k) & 1u ? in : out) += records[k].force_N[c][i];
        in /= static_cast<double>(m);
        out /= static_cast<double>(n - m);
        mc += in * out;
        cc += out * out;
      }
    sum += (mc / cc - 1.0) * (mc / cc - 1.0);
    groups += 1.0;
  }
  return sum / groups / (1.0 / static_cast<double>(m) + 1.0 / static_cast<double>(n - m));
}

// The records of a series are piles too: the gain's pile scatter pools the replicates' and
// the records' variances, per pile, and scales it to the mean of K new piles against n
// (1/K + 1/n). The measurement is the mean of K piles, so each pseudo-measurement is the mean
// of as many as the rest can spare: half the replicates (2 of 4), half the records (3 of 6).
// Where the records scatter more than the few replicates showed (a level of 0.3 against
// 0.1), it follows them.
TEST(PileScatter, ASeriesRecordsCountAsPilesOfItsInstrumentalParameters) {
  std::mt19937_64 rng(41);
  double with = 0.0, without = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    AlignedComparison a = series_case(rng, 4, 6, 0.3, 1.0, 0.0);
    const double expected = std::sqrt((4.0 * group_variance(a.replicates, 2) + 6.0 * group_variance(a.measured_series, 3)) /
                                      10.0 * (1.0 / 6.0 + 1.0 / 4.0));
    const double scatter = gain_scatter(a);
    EXPECT_NEAR(scatter, expected, 1e-9 * expected) << trial;
    with += scatter;
    a.measured_series.clear();  // the replicates alone
    without += gain_scatter(a);
  }
  EXPECT_GT(with / without, 1.8);
}

// The rig's own effects, common to every record, cancel when a record is fitted against the
// others: a gain of 1.3 and a 5 N offset in all of them leave the scatter at the piles'
// (compared with the measurement's gain of 1.3, each record would add 0.3)
TEST(PileScatter, TheRigsEffectsCommonToTheRecordsDoNotCountAsScatter) {
  std::mt19937_64 rng(43);
  double with = 0.0, without = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    AlignedComparison a = series_case(rng, 4, 8, 0.1, 1.3, 5.0);
    with += gain_scatter(a);
    a.measured_series.clear();
    without += gain_scatter(a);
  }
  EXPECT_GT(with / without, 0.7);
  EXPECT_LT(with / without, 1.5);
}

// a pile with a transient of its own: a smooth push (the path's, the same in every pile), a
// 20 N knock 0.03 s wide at a random time (a grain the edge met), 0.5 N of white noise
Record knocked_pile(std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> when(0.3, 2.7);
  const double knock_s = when(rng);
  Record r;
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    const double push = 150.0 * std::pow(std::sin(std::numbers::pi * t / 3.0), 2);
    const double knock = 20.0 * std::max(0.0, 1.0 - std::abs(t - knock_s) / 0.03);
    r.time_s.push_back(t);
    r.force_N[0].push_back(push + knock + 0.5 * unit(rng));
    r.force_N[1].push_back(-0.4 * push + 0.5 * unit(rng));
  }
  return r;
}

// The weights trust the samples where the replicates agree, which is where one more pile's
// knock lands, and the knock pulls its lag. A replicate left out against weights learnt from
// all of them has its own knock weighed as the others' scatter: its lag stays near zero, and
// the pile scatter would be a third of one more pile's lag. Learnt from the others alone, the
// weights treat the left-out pile as they treat a new one.
TEST(PileScatter, AWeightedLagOfOneMorePileScattersAsTheLeftOutPilesWithWeightsLearntWithoutThem) {
  std::mt19937_64 rng(7);
  constexpr int kTrials = 40;
  double lag_squares = 0.0, scatter_squares = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    AlignedComparison a;
    for (int k = 0; k < 6; ++k) a.replicates.push_back(knocked_pile(rng));
    a.band = band_from_replicates(a.replicates);
    a.measured = knocked_pile(rng);  // no lag: any fitted lag is the pile's
    a.noise_sigma_N = {0.5, 0.5, 0.0};
    const Record centre = a.band.centre_record();
    const SampleWeights weights = sample_weights(a);
    ModelContext context{&a.measured, &centre, {}, 0.05, 41};
    context.weights = &weights;
    const double lag = fit_effect_model(context, {"time_lag"}).parameters.front().value;
    const double scatter = pile_scatter(a, context, {"time_lag"}).front().second;
    lag_squares += lag * lag;
    scatter_squares += scatter * scatter;
  }
  // measured: 0.91; with weights learnt from every replicate, 0.30
  const double ratio = std::sqrt(scatter_squares / lag_squares);
  EXPECT_GT(ratio, 0.7) << "the pile scatter against one more pile's lag (RMS over the trials)";
  EXPECT_LT(ratio, 1.4);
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
