// A campaign of three series must name a physical effect that one record of one series cannot
// (docs/analysis.md, "A campaign of several series"), keep each record's instrumental effect
// its own, and name nothing when nothing is hidden. The series are the analytic surrogate
// (surrogate_dig.h, the oracle of the diagnosis tests) scaled per series, as piles of other
// heights scale the forces, each with piles of its own; the measured records come from truth
// piles none of the runs use, with 0.5 N of sensor noise. The hidden friction is set from the
// measured detection limit of one record (below: why eight realizations).
#include <gtest/gtest.h>

#include <deque>
#include <string>
#include <vector>

#include "analysis/aligned_comparison.h"
#include "analysis/campaign_diagnosis.h"
#include "analysis/campaign_report.h"
#include "measured_round_trip.h"
#include "surrogate_dig.h"

namespace analysis {
namespace {

using testing::SurrogateParameters;

struct Series {
  std::string name;
  double force_scale;       // the series' forces against the surrogate's
  std::uint64_t seed_base;  // its piles: seeds seed_base + 1, ...
};

const Series kSeries[] = {{"series-a", 1.0, 0}, {"series-b", 1.4, 1000}, {"series-c", 0.75, 2000}};
constexpr int kReplicates = 5;
constexpr std::uint64_t kTruthSeed = 4242;  // the first realization's truth piles: not among the runs' seeds

Record series_run(const Series& s, const SurrogateParameters& p, std::uint64_t seed) {
  Record r = testing::surrogate_run(p, s.seed_base + seed);
  for (Component c : {Component::horizontal, Component::vertical})
    for (double& f : r.force(c)) f *= s.force_scale;
  return r;
}

// the record of one series: its measurement, baselines and simulator, owned
struct SeriesRecord {
  AlignedComparison aligned;
  CampaignRecord record;
};

// synthesize -> CSV -> load -> align: the truth pile with `friction_deg`, `instrumental` added
// `realization` picks the truth pile and the noise: independent records of the same experiment
SeriesRecord& add_record(std::deque<SeriesRecord>& out, const Series& s, double friction_deg,
                         const std::vector<EffectAssignment>& instrumental = {}, std::uint64_t realization = 0) {
  SurrogateParameters truth_parameters;
  truth_parameters.friction_deg = friction_deg;
  const std::uint64_t truth_seed = kTruthSeed + 100 * realization;
  SimulationRun truth = testing::surrogate_simulation_run(truth_parameters, truth_seed);
  truth.record = series_run(s, truth_parameters, truth_seed);
  truth.directory = "truth-run";
  SynthesisOptions so;
  so.effects = instrumental;
  so.noise_sigma_N = {0.5, 0.5, 0.5};
  so.seed = 99 + s.seed_base + realization;
  const SyntheticMeasurement m = synthesize(truth, so);
  const MeasuredData data = testing::through_files(m.record, m.metadata, "campaign");
  std::vector<Record> replicates;
  for (int k = 1; k <= kReplicates; ++k) replicates.push_back(series_run(s, {}, static_cast<std::uint64_t>(k)));
  SeriesRecord& r = out.emplace_back();
  r.aligned = align_for_comparison(data, replicates);
  DiagnosisInput& in = r.record.input;
  r.record.name = s.name;
  in.aligned = &r.aligned;
  in.metadata = data.metadata;
  in.candidates = {"interface_friction", "sensor_offset", "sensor_gain"};
  in.simulator = [s](std::vector<std::string> overrides) {
    std::uint64_t seed = 1;
    if (!overrides.empty() && overrides.front().rfind("seed=", 0) == 0) {
      seed = std::stoull(overrides.front().substr(5));
      overrides.erase(overrides.begin());
    }
    return series_run(s, testing::parameters_from_overrides(overrides), seed);
  };
  in.probe_piles = {{"seed=1"}, {"seed=2"}, {"seed=3"}};
  in.confirmation_piles = {{"seed=101"}, {"seed=102"}, {"seed=103"}};
  return r;
}

std::vector<CampaignRecord> records_of(const std::deque<SeriesRecord>& series) {
  std::vector<CampaignRecord> out;
  for (const SeriesRecord& s : series) out.push_back(s.record);
  return out;
}

DiagnosisOptions surrogate_options() {
  DiagnosisOptions o;
  o.skip_unimplemented = false;  // the surrogate reads every catalogue key
  return o;
}

bool names(const Diagnosis& d, const std::string& effect) {
  for (const NamedEffect& n : d.effects)
    if (n.effect == effect) return true;
  return false;
}

// the friction's detection limit on one record of series a (deg)
double one_record_friction_limit() {
  std::deque<SeriesRecord> null;
  add_record(null, kSeries[0], 35.0);
  DiagnosisOptions o = surrogate_options();
  o.detection_limits = true;
  const Diagnosis d = diagnose(null.front().record.input, o);
  for (const DetectionLimit& l : d.detection_limits)
    if (l.parameter == "interface_friction") return l.limit;
  ADD_FAILURE() << "no friction limit";
  return 0.0;
}

// Eight realizations (truth piles and noise) of an effect at one record's detection limit
// (3 of its sigmas; 5.2 of the joint's if the sigmas held): whether one record or three name it
// is a matter of chance for any one realization. Measured on the surrogate: a fit there is drawn
// about a fifth of the effect towards the model (a response learnt from noisy probes) and one
// record's sigma is about 1.5 x too small (twelve null records: chi2 / n = 2.4), so the window
// is narrower than sqrt(3) in sigma: one record named it in 1 of 8 realizations, three series
// in 3 of 8. The test asks at most 2 of 8 for one record and 2 more for three series.
TEST(Campaign, AnEffectAtOneRecordsLimitIsNamedMoreOftenFromThreeSeriesBesideEachRecordsOwnOffset) {
  const double limit_deg = one_record_friction_limit();
  ASSERT_GT(limit_deg, 0.1);
  const double friction = 35.0 - limit_deg;
  SCOPED_TRACE("one record's friction limit " + std::to_string(limit_deg) + " deg, hidden " + std::to_string(friction));
  int single_named = 0, campaigns_named = 0;
  for (std::uint64_t k = 0; k < 8; ++k) {
    // one record of one series, as a campaign of one
    std::deque<SeriesRecord> one;
    add_record(one, kSeries[0], friction, {}, k);
    const CampaignDiagnosis single = diagnose_campaign(records_of(one), surrogate_options());
    single_named += single.named.has_value() || names(single.records.front(), "interface_friction");

    // one record of each of three series, series b with a re-zeroed vertical cell of its own
    std::deque<SeriesRecord> three;
    add_record(three, kSeries[0], friction, {}, k);
    add_record(three, kSeries[1], friction, {parse_effect_assignment("sensor_offset.fz=12")}, k);
    add_record(three, kSeries[2], friction, {}, k);
    const CampaignDiagnosis d = diagnose_campaign(records_of(three), surrogate_options());
    SCOPED_TRACE("realization " + std::to_string(k) + "\n" + campaign_summary(single) + "\n" + campaign_summary(d));
    // the offset is series b's alone; the friction profile there refits it
    EXPECT_TRUE(names(d.records[1], "sensor_offset"));
    EXPECT_FALSE(names(d.records[0], "sensor_offset"));
    EXPECT_FALSE(names(d.records[2], "sensor_offset"));
    const auto profile = std::find_if(d.records[1].profiles.begin(), d.records[1].profiles.end(),
                                      [](const EffectProfile& p) { return p.effect == "interface_friction"; });
    ASSERT_NE(profile, d.records[1].profiles.end());
    EXPECT_FALSE(profile->nuisance_terms.empty());
    std::fprintf(stderr, "REAL %d\n%s\n%s\n", (int)k, campaign_summary(single).c_str(), campaign_summary(d).c_str());
    if (!d.named) continue;
    ++campaigns_named;
    EXPECT_EQ(d.named->effect, "interface_friction");
    EXPECT_NEAR(d.named->value, friction, 4.0 * d.named->sigma);
    EXPECT_LT(d.named->sigma, limit_deg / 3.0 / 1.3) << "three records constrain it better than one";
    EXPECT_EQ(d.verdict, Verdict::cause_found);
    ASSERT_EQ(d.confirmations.size(), 3u);
    for (const RecordConfirmation& c : d.confirmations)
      for (const ConfirmedCell& cell : c.confirmation.cells) EXPECT_FALSE(cell.worse) << c.record;
    const std::string json = scene::json_text(campaign_json(d, {}));
    EXPECT_NE(json.find("\"records_constraining\": 3"), std::string::npos);
  }
  std::fprintf(stderr, "COUNTS single %d campaigns %d limit %g\n", single_named, campaigns_named, limit_deg);
  EXPECT_LE(single_named, 2);
  EXPECT_GE(campaigns_named, single_named + 2);
}

TEST(Campaign, ThreeNullRecordsNameNothing) {
  std::deque<SeriesRecord> three;
  for (const Series& s : kSeries) add_record(three, s, 35.0);
  const CampaignDiagnosis d = diagnose_campaign(records_of(three), surrogate_options());
  EXPECT_EQ(d.verdict, Verdict::no_significant_discrepancy) << campaign_summary(d);
  EXPECT_FALSE(d.named.has_value());
  EXPECT_FALSE(d.suspect.has_value());
  ASSERT_FALSE(d.shared.empty()) << "every physical candidate is fitted jointly";
  for (const SharedEffectFit& f : d.shared) EXPECT_LT(f.significance(), 3.0) << f.effect;
}

// two records whose frictions lie 20 deg apart cannot share one value: the campaign says so
TEST(Campaign, RecordsThatDisagreeAreSaidToDisagree) {
  std::deque<SeriesRecord> two;
  add_record(two, kSeries[0], 25.0);
  add_record(two, kSeries[1], 45.0);
  const CampaignDiagnosis d = diagnose_campaign(records_of(two), surrogate_options());
  SCOPED_TRACE(campaign_summary(d));
  const auto friction = std::find_if(d.shared.begin(), d.shared.end(),
                                     [](const SharedEffectFit& f) { return f.effect == "interface_friction"; });
  ASSERT_NE(friction, d.shared.end());
  EXPECT_LT(friction->consistency_p(), 0.01);
  bool said = false;
  for (const std::string& m : d.messages) said = said || m.find("disagree") != std::string::npos;
  EXPECT_TRUE(said) << "records that disagree are said to, named or not";
}

}  // namespace
}  // namespace analysis
