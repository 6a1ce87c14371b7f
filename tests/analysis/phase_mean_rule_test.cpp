// The comparison's phase-mean rule (comparison.h) on synthetic piles, by Monte Carlo: a
// measurement that is one more pile (or the mean of a series of piles) passes all the cells
// together as often as asked, and a shift of a phase's mean that the per-sample rule misses
// is found.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/comparison.h"
#include "analysis/prediction_band.h"
#include "analysis/seeded_random.h"

namespace analysis {
namespace {

constexpr std::size_t kSamples = 200;  // 2 s at 100 Hz

// approach, penetration, rotate and lift: 0.5, 0.7, 0.8 s
PhaseSegmentation three_phases() {
  PhaseSegmentation p;
  p.labels.assign(50, Phase::approach);
  p.labels.resize(120, Phase::penetration);
  p.labels.resize(kSamples, Phase::rotate_and_lift);
  p.intervals = {{Phase::approach, 0, 50, 0.0, 0.49},
                 {Phase::penetration, 50, 120, 0.5, 1.19},
                 {Phase::rotate_and_lift, 120, kSamples, 1.2, 1.99}};
  return p;
}

// one pile's record: a common dig (0 N before contact, a ramp to 300 N horizontal and -150 N
// vertical, then a plateau) plus the pile's chaos, AR(1) with a correlation time of 0.15 s and
// chaos_N of std once the bucket is in the pile, plus `shift_N` on the penetration
// phase's horizontal force
Record pile(SeededRandom& random, double chaos_N, double shift_N = 0.0) {
  const double phi = std::exp(-0.01 / 0.15);
  Record r;
  double ax = chaos_N * random.normal(), az = chaos_N * random.normal();
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    const double engaged = t < 0.5 ? 0.0 : std::min(1.0, (t - 0.5) / 0.7);
    ax = phi * ax + std::sqrt(1.0 - phi * phi) * chaos_N * random.normal();
    az = phi * az + std::sqrt(1.0 - phi * phi) * chaos_N * random.normal();
    r.time_s.push_back(t);
    const double in_pile = t < 0.5 ? 0.0 : 1.0;
    r.force(Component::horizontal).push_back(300.0 * engaged + in_pile * ax + (i >= 50 && i < 120 ? shift_N : 0.0));
    r.force(Component::vertical).push_back(-150.0 * engaged + in_pile * az);
  }
  return r;
}

struct Series {
  Record mean;
  std::vector<Record> records;
};

Series series(SeededRandom& random, std::size_t k, double chaos_N, double shift_N) {
  Series s;
  for (std::size_t j = 0; j < k; ++j) s.records.push_back(pile(random, chaos_N, shift_N));
  s.mean = s.records.front();
  for (Component c : {Component::horizontal, Component::vertical})
    for (std::size_t i = 0; i < kSamples; ++i) {
      double sum = 0.0;
      for (const Record& r : s.records) sum += r.force(c)[i];
      s.mean.force(c)[i] = sum / static_cast<double>(k);
    }
  return s;
}

struct Rates {
  double phase_mean = 0.0;  // share of trials with any cell beyond its phase-mean tolerance
  double any = 0.0;         // share of trials the comparison calls significant
  double penetration_fx = 0.0;  // share with the penetration's horizontal force significant
};

// trials of n runs against a measurement of k records (k = 1: one record), with and without
// handing the comparison the series' records
Rates rates(std::uint64_t seed, int trials, std::size_t n, std::size_t k, double run_chaos_N, double rig_chaos_N,
            double shift_N, double family_sigmas, bool give_records = true) {
  SeededRandom random(seed);
  const PhaseSegmentation phases = three_phases();
  SignificanceOptions options;
  options.mean_family_sigmas = family_sigmas;
  Rates out;
  for (int t = 0; t < trials; ++t) {
    std::vector<Record> runs;
    for (std::size_t j = 0; j < n; ++j) runs.push_back(pile(random, run_chaos_N));
    const Series measured = series(random, k, rig_chaos_N, shift_N);
    const ScatterBand band = band_from_replicates(runs, BandKind::prediction, 2.0, k);
    const Comparison c = compare(measured.mean, band, phases, {0.5, 0.5, 0.5}, options,
                                 give_records && k > 1 ? std::span<const Record>(measured.records)
                                                       : std::span<const Record>());
    bool beyond = false;
    for (const ComponentComparison& cc : c.components)
      beyond = beyond || (cc.phase_mean_tolerance_N > 0.0 && std::abs(cc.mean_residual_N) > cc.phase_mean_tolerance_N);
    out.phase_mean += beyond ? 1.0 / trials : 0.0;
    out.any += c.any_significant ? 1.0 / trials : 0.0;
    out.penetration_fx += c.find(Phase::penetration, Component::horizontal)->significant ? 1.0 / trials : 0.0;
  }
  return out;
}

constexpr int kTrials = 2000;  // binomial std of a 4.5 % share: 0.5 %

// one more pile, and a series whose piles scatter as the runs' or a third as much: the cells
// together (2 components x (3 phases + the whole record)) pass it at least 95.45 % of the time
TEST(PhaseMeanRule, PassesAMeasurementWithinTheScatterAsOftenAsTheFamilyAsks) {
  const double allowed = 1.0 - gaussian_coverage(2.0) + 0.015;  // + 3 binomial std
  const double one_pile = rates(1, kTrials, 6, 1, 30.0, 30.0, 0.0, 2.0).phase_mean;
  EXPECT_LT(one_pile, allowed);
  // Bonferroni over correlated cells is conservative, not blind: 3.6 % measured
  EXPECT_GT(one_pile, 0.015);
  EXPECT_LT(rates(2, kTrials, 10, 10, 30.0, 30.0, 0.0, 2.0).phase_mean, allowed);
  EXPECT_LT(rates(3, kTrials, 10, 10, 30.0, 10.0, 0.0, 2.0).phase_mean, allowed);
}

// A pile whose chaos is also a level that lasts each phase (the payload a pile holds, a force
// chain that stays): a cell's samples then lie outside the band together. Every rule, the
// per-sample ones too, must pass one more such pile as often as the family asks.
TEST(PhaseMeanRule, PassesOneMorePileWhoseChaosIsALevelPerPhaseAsOftenAsTheFamilyAsks) {
  constexpr int kLevelTrials = 2000;
  SeededRandom random(6);
  const PhaseSegmentation phases = three_phases();
  auto levelled = [&](double level_N) {
    Record r = pile(random, 10.0);
    for (const PhaseInterval& p : phases.intervals) {
      if (p.phase == Phase::approach) continue;  // the bucket is in the air
      for (Component c : {Component::horizontal, Component::vertical}) {
        const double level = level_N * random.normal();
        for (std::size_t i = p.begin; i < p.end; ++i) r.force(c)[i] += level;
      }
    }
    return r;
  };
  int flagged = 0;
  for (int t = 0; t < kLevelTrials; ++t) {
    std::vector<Record> runs;
    for (int j = 0; j < 6; ++j) runs.push_back(levelled(30.0));
    const Comparison c = compare(levelled(30.0), band_from_replicates(runs), phases, {0.5, 0.5, 0.5});
    flagged += c.any_significant;
  }
  // measured: 4.1 %; with the per-sample rules at the band's own coverage, 22.5 %
  EXPECT_LT(static_cast<double>(flagged) / kLevelTrials, 1.0 - gaussian_coverage(2.0) + 0.015);
}

// without the family's share (each cell at 2 sigma) the same null is flagged far more often (18 %
// of the trials measured)
TEST(PhaseMeanRule, EachCellAtTwoSigmaWouldFlagTheNullTooOften) {
  SeededRandom random(4);
  const PhaseSegmentation phases = three_phases();
  int flagged = 0;
  for (int t = 0; t < kTrials; ++t) {
    std::vector<Record> runs;
    for (int j = 0; j < 6; ++j) runs.push_back(pile(random, 30.0));
    const Record measured = pile(random, 30.0);
    const ScatterBand band = band_from_replicates(runs);
    bool beyond = false;
    for (const PhaseInterval& p : phases.intervals)
      for (Component c : {Component::horizontal, Component::vertical}) {
        std::vector<double> means;
        for (const Record& r : runs) {
          double sum = 0.0;
          for (std::size_t i = p.begin; i < p.end; ++i) sum += r.force(c)[i];
          means.push_back(sum / static_cast<double>(p.end - p.begin));
        }
        double residual = 0.0;
        for (std::size_t i = p.begin; i < p.end; ++i) residual += measured.force(c)[i] - band.centre_N[static_cast<std::size_t>(c)][i];
        residual /= static_cast<double>(p.end - p.begin);
        beyond = beyond || std::abs(residual) > mean_difference_half_width(means, {}, 1, gaussian_coverage(2.0));
      }
    flagged += beyond;
  }
  EXPECT_GT(static_cast<double>(flagged) / kTrials, 0.08);
}

// a series of ten whose penetration is 20 N stronger in the horizontal force, the rig's piles
// scattering a third as much as the runs' (30 against 10 N; the paper's case on
// small-dig-through: 231 against 77 N): found in 56 % of the trials with the records' own
// scatter, in 34 % by the per-sample rule alone (mean_family_sigmas = 0), in 37 % when the
// runs' scatter stands for the records' (the same draws each time)
TEST(PhaseMeanRule, FindsAShiftOfAPhaseMeanThatThePerSampleRuleMisses) {
  constexpr int kShiftTrials = 1000;  // binomial std of the shares: 1.6 %
  const Rates with_records = rates(5, kShiftTrials, 10, 10, 30.0, 10.0, 20.0, 2.0);
  const Rates per_sample_only = rates(5, kShiftTrials, 10, 10, 30.0, 10.0, 20.0, 0.0);
  const Rates runs_scatter = rates(5, kShiftTrials, 10, 10, 30.0, 10.0, 20.0, 2.0, false);
  EXPECT_GT(with_records.penetration_fx, 0.5);
  EXPECT_LT(per_sample_only.penetration_fx, 0.45);
  EXPECT_GT(with_records.penetration_fx, runs_scatter.penetration_fx + 0.1);
  EXPECT_EQ(per_sample_only.phase_mean, 0.0);  // the rule switched off
}

TEST(PhaseMeanRule, RefusesARecordOfTheSeriesOffTheBandsTimes) {
  SeededRandom random(6);
  std::vector<Record> runs = {pile(random, 30.0), pile(random, 30.0), pile(random, 30.0)};
  Series s = series(random, 3, 30.0, 0.0);
  s.records[1].force(Component::vertical).pop_back();
  EXPECT_THROW(compare(s.mean, band_from_replicates(runs, BandKind::prediction, 2.0, 3), three_phases(),
                       {0.5, 0.5, 0.5}, {}, s.records),
               std::invalid_argument);
}

}  // namespace
}  // namespace analysis
