// Spikes are named against what the filter also finds in the model's own runs: a DEM
// record has sharp transients (grain impacts) that are no instrument's fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "analysis/aligned_comparison.h"
#include "analysis/diagnosis.h"
#include "analysis/diagnosis_report.h"
#include "analysis/seeded_random.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

// `count` one-sample pulses of `amplitude_N` on the horizontal force while the bucket
// is in the pile (seeded times)
void add_impacts(Record& r, const testing::SyntheticDig& dig, int count, double amplitude_N, std::uint64_t seed) {
  SeededRandom draw(seed);
  std::vector<double>& fx = r.force(Component::horizontal);
  for (int k = 0; k < count; ++k) {
    const double t = draw.uniform(dig.contact_s + 0.5, dig.separation_s() - 0.5);
    const auto i = static_cast<std::size_t>((t - r.time_s.front()) * dig.sampling_rate_Hz);
    fx[std::min(i, fx.size() - 1)] += amplitude_N;
  }
}

bool spikes_named(const Diagnosis& d) {
  return std::any_of(d.effects.begin(), d.effects.end(), [](const NamedEffect& n) { return n.effect == "spikes"; });
}

Diagnosis diagnose_against(int measured_impacts, int replicate_impacts) {
  const testing::SyntheticDig dig;
  MeasuredData m;
  m.record = dig.make();
  testing::add_force_noise(m.record, 0.5, 7);
  add_impacts(m.record, dig, measured_impacts, 25.0, 8);
  std::vector<Record> replicates;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    replicates.push_back(dig.make());
    add_impacts(replicates.back(), dig, replicate_impacts, 25.0, 100 + k);
  }
  const AlignedComparison a = align_for_comparison(m, replicates);
  DiagnosisInput in;
  in.aligned = &a;
  return diagnose(in);
}

TEST(SpikeRate, TransientsTheModelHasTooAreNotSpikes) {
  // 12 impacts in the measurement and in each run: the model explains them
  EXPECT_FALSE(spikes_named(diagnose_against(12, 12))) << diagnosis_summary(diagnose_against(12, 12));
  // the same 12 against runs without transients: more than noise explains
  EXPECT_TRUE(spikes_named(diagnose_against(12, 0)));
  // 60 against the runs' 12: far more than the model's own
  EXPECT_TRUE(spikes_named(diagnose_against(60, 12)));
}

}  // namespace
}  // namespace analysis
