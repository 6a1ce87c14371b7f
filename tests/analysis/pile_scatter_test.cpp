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

// A gain fitted to each record in turn against the mean of the others, by least squares
// over both components: sum m c / sum c^2 (the oracle of a gain-only model); the squared
// distances from 1, each "one of n against n - 1" scaled to one pile against the rest
double leave_one_out_squares(const std::vector<Record>& records) {
  const double n = static_cast<double>(records.size());
  double sum = 0.0;
  for (std::size_t j = 0; j < records.size(); ++j) {
    double mc = 0.0, cc = 0.0;
    for (std::size_t c = 0; c < 2; ++c)
      for (std::size_t i = 0; i < kSamples; ++i) {
        double centre = 0.0;
        for (std::size_t k = 0; k < records.size(); ++k)
          if (k != j) centre += records[k].force_N[c][i] / (n - 1.0);
        mc += records[j].force_N[c][i] * centre;
        cc += centre * centre;
      }
    sum += (mc / cc - 1.0) * (mc / cc - 1.0);
  }
  return sum / (1.0 + 1.0 / (n - 1.0));
}

// The records of a series are piles too: the gain's pile scatter pools the replicates' and
// the records' leave-one-out fits, per pile, and scales the variance to the mean of K new
// piles against n (1/K + 1/n). Where the records scatter more than the few replicates
// showed (a level of 0.3 against 0.1), it follows them.
TEST(PileScatter, ASeriesRecordsCountAsPilesOfItsInstrumentalParameters) {
  std::mt19937_64 rng(41);
  double with = 0.0, without = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    AlignedComparison a = series_case(rng, 4, 8, 0.3, 1.0, 0.0);
    const double expected = std::sqrt((leave_one_out_squares(a.replicates) + leave_one_out_squares(a.measured_series)) /
                                      12.0 * (1.0 / 8.0 + 1.0 / 4.0));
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
