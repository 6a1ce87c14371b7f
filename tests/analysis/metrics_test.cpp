// Metrics and the significance rule against cases computable by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/comparison.h"
#include "analysis/metrics.h"
#include "two_phases.h"

namespace analysis {
namespace {

// 10 samples at 1 Hz, two phases of 5 samples each
Record ten_samples(std::vector<double> fx, std::vector<double> fz) {
  Record r;
  for (int i = 0; i < 10; ++i) r.time_s.push_back(i);
  r.force(Component::horizontal) = std::move(fx);
  r.force(Component::vertical) = std::move(fz);
  return r;
}

using testing::two_phases;

TEST(Metrics, HandComputedCase) {
  const Record measured = ten_samples({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {-1, -2, -3, -2, -1, 10, 10, 10, 10, 10});
  // sim: fx = meas + 2 in penetration, meas - 1 in lift; fz peak -6 at t=1 and payload 12
  const Record simulated = ten_samples({2, 3, 4, 5, 6, 4, 5, 6, 7, 8}, {-1, -6, -3, -2, -1, 12, 12, 12, 12, 12});
  const MetricsTable table = compute_metrics(measured, simulated, two_phases(), 2.0);

  const ComponentMetrics& fx_pen = *table.find(Phase::penetration)->find(Component::horizontal);
  EXPECT_DOUBLE_EQ(fx_pen.bias_N, 2.0);
  EXPECT_DOUBLE_EQ(fx_pen.rmse_N, 2.0);
  EXPECT_DOUBLE_EQ(fx_pen.peak_measured_N, 4.0);
  EXPECT_DOUBLE_EQ(fx_pen.peak_ratio, 6.0 / 4.0);

  const ComponentMetrics& fx_whole = *table.whole.find(Component::horizontal);
  EXPECT_DOUBLE_EQ(fx_whole.bias_N, (5 * 2.0 - 5 * 1.0) / 10.0);
  EXPECT_DOUBLE_EQ(fx_whole.rmse_N, std::sqrt((5 * 4.0 + 5 * 1.0) / 10.0));

  const ComponentMetrics& fz_pen = *table.find(Phase::penetration)->find(Component::vertical);
  EXPECT_DOUBLE_EQ(fz_pen.peak_measured_N, -3.0);  // largest |value|, sign kept
  EXPECT_DOUBLE_EQ(fz_pen.peak_simulated_N, -6.0);
  EXPECT_DOUBLE_EQ(fz_pen.peak_ratio, 2.0);
  EXPECT_DOUBLE_EQ(fz_pen.peak_shift_s, 1.0 - 2.0);
  EXPECT_DOUBLE_EQ(fz_pen.bias_N, -4.0 / 5.0);

  // payload over the last 2 s: samples at t = 7, 8, 9
  EXPECT_DOUBLE_EQ(table.payload.measured_N, 10.0);
  EXPECT_DOUBLE_EQ(table.payload.simulated_N, 12.0);
  EXPECT_DOUBLE_EQ(table.payload.difference_N, 2.0);
}

TEST(Metrics, RecordsOnDifferentTimesAreRejected) {
  Record a = ten_samples(std::vector<double>(10, 0.0), std::vector<double>(10, 0.0));
  Record b = a;
  b.time_s[3] += 0.5;
  EXPECT_THROW(compute_metrics(a, b, two_phases()), std::invalid_argument);
}

TEST(ScatterBand, MeanAndStdOfReplicates) {
  const std::vector<Record> replicates = {ten_samples(std::vector<double>(10, 1.0), std::vector<double>(10, 0.0)),
                                          ten_samples(std::vector<double>(10, 3.0), std::vector<double>(10, 0.0))};
  const ScatterBand band = band_from_replicates(replicates, BandKind::mean_std, 2.0);
  EXPECT_DOUBLE_EQ(band.centre_N[0][4], 2.0);
  EXPECT_DOUBLE_EQ(band.half_width_N[0][4], 2.0 * std::sqrt(2.0));  // sample std of {1, 3} is sqrt 2
  const ScatterBand range = band_from_replicates(replicates, BandKind::min_max);
  EXPECT_DOUBLE_EQ(range.half_width_N[0][4], 1.0);
}

// band half-width 3 N, noise 2 N at k_n = 2: tau = sqrt(9 + 16) = 5 N everywhere
ScatterBand band_of_width_3(const Record& centre) {
  ScatterBand band = band_from_single(centre);
  for (auto& h : band.half_width_N)
    for (double& v : h) v = 3.0;
  return band;
}

TEST(Comparison, OffsetInsideTheToleranceIsNotSignificant) {
  const Record centre = ten_samples(std::vector<double>(10, 50.0), std::vector<double>(10, 0.0));
  const Record measured = ten_samples(std::vector<double>(10, 54.9), std::vector<double>(10, 0.0));
  const Comparison c = compare(measured, band_of_width_3(centre), two_phases(), {2.0, 2.0, 2.0});
  const ComponentComparison& fx = *c.find(std::nullopt, Component::horizontal);
  EXPECT_DOUBLE_EQ(fx.mean_tolerance_N, 5.0);
  EXPECT_NEAR(fx.mean_residual_N, 4.9, 1e-12);
  EXPECT_FALSE(fx.significant);
  EXPECT_FALSE(c.any_significant);
}

TEST(Comparison, OffsetOutsideTheToleranceIsSignificant) {
  const Record centre = ten_samples(std::vector<double>(10, 50.0), std::vector<double>(10, 0.0));
  const Record measured = ten_samples(std::vector<double>(10, 55.1), std::vector<double>(10, 0.0));
  const Comparison c = compare(measured, band_of_width_3(centre), two_phases(), {2.0, 2.0, 2.0});
  EXPECT_TRUE(c.find(Phase::penetration, Component::horizontal)->significant);
  EXPECT_EQ(c.find(Phase::penetration, Component::horizontal)->reason, "offset and shape");
  EXPECT_FALSE(c.find(Phase::penetration, Component::vertical)->significant);
}

TEST(Comparison, ShapeDifferenceWithZeroMeanIsSignificantOnlyWhenFrequent) {
  const Record centre = ten_samples(std::vector<double>(10, 0.0), std::vector<double>(10, 0.0));
  // one sample in five at +-8 N (outside tau = 5): 20 % <= 25 %, not significant
  const Record rare = ten_samples({8, 0, 0, 0, 0, -8, 0, 0, 0, 0}, std::vector<double>(10, 0.0));
  EXPECT_FALSE(compare(rare, band_of_width_3(centre), two_phases(), {2.0, 2.0, 2.0})
                   .find(Phase::penetration, Component::horizontal)->significant);
  // two in five, alternating sign (mean 0): 40 % > 25 %, significant by shape
  const Record frequent = ten_samples({8, -8, 0, 0, 0, 0, 0, 0, 0, 0}, std::vector<double>(10, 0.0));
  const ComponentComparison& fx =
      *compare(frequent, band_of_width_3(centre), two_phases(), {2.0, 2.0, 2.0}).find(Phase::penetration, Component::horizontal);
  EXPECT_TRUE(fx.significant);
  EXPECT_EQ(fx.reason, "shape");
  EXPECT_DOUBLE_EQ(fx.outside_fraction, 0.4);
}

}  // namespace
}  // namespace analysis
