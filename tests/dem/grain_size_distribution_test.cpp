#include "dem/grain_size_distribution.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dem/random.h"

namespace dem {
namespace {

// mass-weighted cumulative distribution of a sample, in percent
double sample_percent_finer(const std::vector<double>& sizes, double d) {
  double below = 0.0, total = 0.0;
  for (double s : sizes) {
    const double m = s * s * s;
    total += m;
    if (s <= d) below += m;
  }
  return 100.0 * below / total;
}

TEST(GrainSizeDistribution, MassWeightedSampleFollowsTheCurve) {
  const GrainSizeDistribution gsd({{0.008, 0}, {0.010, 10}, {0.014, 50}, {0.017, 80}, {0.022, 100}});
  std::vector<double> sizes;
  for (int i = 0; i < 20000; ++i) sizes.push_back(gsd.sample_size_m(random_uniform(7, 1, static_cast<std::uint64_t>(i))));
  double worst = 0.0;
  for (double d = 0.008; d <= 0.022; d += 0.0005)
    worst = std::max(worst, std::abs(sample_percent_finer(sizes, d) - gsd.percent_finer_by_mass(d)));
  EXPECT_LT(worst, 2.0) << "worst deviation in percentage points";
  for (double s : sizes) {
    EXPECT_GE(s, 0.008);
    EXPECT_LE(s, 0.022);
  }
}

TEST(GrainSizeDistribution, SamplingByMassWouldFailTheCheck) {
  // the comparison above must be able to fail: drawing sizes from the mass curve
  // itself (a common mistake) over-weights the large grains
  const GrainSizeDistribution gsd({{0.008, 0}, {0.022, 100}});
  std::vector<double> wrong;
  for (int i = 0; i < 20000; ++i) {
    const double u = random_uniform(7, 2, static_cast<std::uint64_t>(i));
    wrong.push_back(gsd.size_at_percent_m(100.0 * u));
  }
  EXPECT_GT(std::abs(sample_percent_finer(wrong, 0.014) - gsd.percent_finer_by_mass(0.014)), 2.0);
}

TEST(GrainSizeDistribution, InterpolatesInLogSize) {
  const GrainSizeDistribution gsd({{0.01, 0}, {0.02, 100}});
  EXPECT_NEAR(gsd.percent_finer_by_mass(std::sqrt(0.01 * 0.02)), 50.0, 1e-12);
  EXPECT_NEAR(gsd.size_at_percent_m(50.0), std::sqrt(0.01 * 0.02), 1e-15);
}

TEST(GrainSizeDistribution, RejectsMalformedCurves) {
  EXPECT_THROW(GrainSizeDistribution({{0.01, 0}}), std::invalid_argument);
  EXPECT_THROW(GrainSizeDistribution({{0.02, 0}, {0.01, 100}}), std::invalid_argument);
  EXPECT_THROW(GrainSizeDistribution({{0.01, 0}, {0.015, 60}, {0.02, 50}}), std::invalid_argument);
  EXPECT_THROW(GrainSizeDistribution({{0.01, 5}, {0.02, 100}}), std::invalid_argument);
  EXPECT_THROW(GrainSizeDistribution({{-0.01, 0}, {0.02, 100}}), std::invalid_argument);
}

}  // namespace
}  // namespace dem
