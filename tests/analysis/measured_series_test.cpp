// A series of measured records of one dig (each on its own pile) compared as their mean:
// records put on the first one's clock by the path, averaged, the noise and the band those
// of a mean of K piles.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "analysis/aligned_comparison.h"
#include "analysis/prediction_band.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

// one record of the dig: the pile's forces scaled, touching contact_delay_s later along the
// same path, with white noise
MeasuredData record_of(double scale, double contact_delay_s, std::uint64_t noise_seed, double push_rate_m_s = 0.05) {
  testing::SyntheticDig dig;
  dig.push_rate_m_s = push_rate_m_s;
  MeasuredData m;
  m.record = dig.make();
  testing::SyntheticDig later = dig;
  later.contact_s += contact_delay_s;
  for (std::size_t i = 0; i < m.record.size(); ++i) {
    m.record.force(Component::horizontal)[i] = scale * later.horizontal_N(m.record.time_s[i]);
    m.record.force(Component::vertical)[i] = scale * later.vertical_N(m.record.time_s[i]);
  }
  testing::add_force_noise(m.record, 0.5, noise_seed);
  return m;
}

std::vector<Record> replicates() {
  std::vector<Record> runs;
  for (double scale : {0.95, 1.0, 1.08}) {
    testing::SyntheticDig dig;
    dig.horizontal_capacity_N *= scale;
    dig.payload_N *= scale;
    runs.push_back(dig.make());
  }
  return runs;
}

double plateau_mean_N(const AlignedComparison& a) {
  // the penetration's plateau: every record at its capacity from 4 s after contact (200 N at 60 N/s)
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < a.measured.size(); ++i)
    if (a.measured.time_s[i] > 4.0 && a.measured.time_s[i] < 5.5) sum += a.measured.force(Component::horizontal)[i], ++n;
  return sum / n;
}

TEST(MeasuredSeries, IsComparedAsTheMeanOfItsRecordsWithTheScatterOfKPiles) {
  const std::vector<MeasuredData> series{record_of(1.0, 0.0, 1), record_of(1.2, 0.3, 2), record_of(0.9, -0.2, 3),
                                         record_of(1.1, 0.1, 4)};
  const std::vector<Record> runs = replicates();
  const AlignedComparison four = align_for_comparison(series, runs);
  const AlignedComparison one = align_for_comparison(series.front(), runs);
  EXPECT_EQ(four.measured_records, 4u);
  EXPECT_EQ(one.measured_records, 1u);
  EXPECT_NEAR(plateau_mean_N(four), 200.0 * (1.0 + 1.2 + 0.9 + 1.1) / 4.0, 0.5);
  EXPECT_NEAR(plateau_mean_N(one), 200.0, 0.5);
  // on the first record's clock by the path: the second record's rise starts 0.3 s after the
  // first's, so at 0.2 s after contact the mean holds the first, third and fourth records only
  // (60 N/s x 0.2 s, 0.4 s and 0.1 s), not what contact-zeroed records would sum to
  double at = 0.0;
  for (std::size_t i = 0; i < four.measured.size(); ++i)
    if (std::abs(four.measured.time_s[i] - 0.2) < 1e-6) at = four.measured.force(Component::horizontal)[i];
  EXPECT_NEAR(at, 60.0 * (1.0 * 0.2 + 0.9 * 0.4 + 1.1 * 0.1) / 4.0, 1.5);
  // noise: 0.5 N per record, over sqrt(4)
  EXPECT_NEAR(four.noise_sigma_N[0], 0.25, 0.04);
  EXPECT_NEAR(one.noise_sigma_N[0], 0.5, 0.08);
  // the band holds the next mean of four piles: narrower than one pile's by the factor
  const double ratio = prediction_factor(3, gaussian_coverage(2.0), 4) / prediction_factor(3, gaussian_coverage(2.0));
  const std::size_t i = four.measured.size() / 2;
  ASSERT_GT(one.band.half_width_N[0][i], 1.0);
  EXPECT_NEAR(four.band.half_width_N[0][i], ratio * one.band.half_width_N[0][i], 1e-9);
}

TEST(MeasuredSeries, ARecordOnAnotherPathStaysAtItsOwnContact) {
  const std::vector<MeasuredData> series{record_of(1.0, 0.0, 1), record_of(1.0, 0.3, 2, 0.07)};
  const AlignedComparison a = align_for_comparison(series, replicates());
  bool kept = false;
  for (const std::string& note : a.notes) kept = kept || note.find("measured record 2: kept at its own force contact") == 0;
  EXPECT_TRUE(kept);
}

TEST(MeasuredSeries, ARecordWithoutAComponentOfTheFirstIsRefused) {
  MeasuredData second = record_of(1.0, 0.0, 2);
  second.record.force(Component::vertical).clear();
  const std::vector<MeasuredData> series{record_of(1.0, 0.0, 1), second};
  EXPECT_THROW(align_for_comparison(series, replicates()), std::invalid_argument);
  EXPECT_THROW(align_for_comparison(std::span<const MeasuredData>{}, replicates()), std::invalid_argument);
}

}  // namespace
}  // namespace analysis
