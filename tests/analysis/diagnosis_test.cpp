// The diagnosis must find an effect hidden in synthetic measured data and
// nothing when nothing is hidden. Physical effects use the analytic surrogate
// of surrogate_dig.h as the simulator (the oracle: it is what "re-simulation"
// returns here, not DEM). Each hidden value is drawn from a seeded generator
// the diagnosis never sees; the measurement comes from an independent pile
// seed (its own chaos), with 0.5 N of sensor noise.
//
// Tolerances: a fitted value must lie within 4 of its own stated sigma of the
// hidden one (the sigma includes the n/n_eff inflation for correlated
// residuals; 4 sigma fails by chance with probability 6e-5), and the sigma must
// be small enough to be informative (bounds per effect below). The extended
// model's whole-record RMSE must be at most 60 % of the baseline's: the hidden
// effects are drawn at least 2x the chaos (4 N) in size, so a correct model removes most of the
// systematic part and leaves chaos and noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>
#include <set>

#include "analysis/aligned_comparison.h"
#include "analysis/diagnosis.h"
#include "analysis/diagnosis_report.h"
#include "analysis/measured_csv.h"
#include "analysis/measured_data.h"
#include "analysis/prediction_band.h"
#include "analysis/synthesis.h"
#include "measured_round_trip.h"
#include "surrogate_dig.h"

namespace analysis {
namespace {

using testing::SurrogateParameters;

constexpr std::uint64_t kTruthSeed = 4242;  // the "real" pile: not among the replicate seeds
constexpr int kReplicates = 5;

struct Case {
  SurrogateParameters truth;
  std::vector<std::string> truth_overrides;
  std::vector<EffectAssignment> instrumental;
  bool keep_unit_weight = true;
  double unit_weight_scale = 1.0;  // the lab's unit weight times this: a pile unlike the simulated ones
  std::size_t spikes = 0;
  std::vector<std::string> candidates;  // empty: the whole catalogue
  RunBatch prepare_runs;                                         // given to the diagnosis
  std::function<void(const std::vector<std::string>&)> on_simulate;  // sees each simulator call
};

struct Outcome {
  Diagnosis diagnosis;
  AlignedComparison aligned;
};

const ErrorCell* whole_record(const Diagnosis& d, Component c) {
  for (const ErrorCell& e : d.errors)
    if (!e.phase && e.component == c) return &e;
  return nullptr;
}

const NamedEffect* named(const Diagnosis& d, const std::string& effect) {
  for (const NamedEffect& n : d.effects)
    if (n.effect == effect) return &n;
  return nullptr;
}

const ParameterEstimate* estimate(const NamedEffect& n, const std::string& name) {
  for (const ParameterEstimate& p : n.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

// synthesize -> write CSV + metadata -> load (validation) -> align -> diagnose
Outcome run_case(const Case& c, DiagnosisOptions options = {}) {
  options.skip_unimplemented = false;  // the surrogate reads every catalogue key
  SimulationRun truth = testing::surrogate_simulation_run(c.truth, kTruthSeed, c.truth_overrides);
  truth.directory = "truth-run";
  SynthesisOptions so;
  so.effects = c.instrumental;
  for (std::size_t k = 0; k < c.truth_overrides.size(); ++k) {
    const std::string& o = c.truth_overrides[k];
    for (const EffectInfo& e : effect_catalogue())
      if (!e.scene_key.empty() && o.rfind(e.scene_key + "=", 0) == 0)
        so.effects.push_back(parse_effect_assignment(e.name + "=" + o.substr(e.scene_key.size() + 1)));
  }
  so.noise_sigma_N = {0.5, 0.5, 0.5};
  so.spikes = c.spikes;
  so.seed = 99;
  SyntheticMeasurement m = synthesize(truth, so);
  if (!c.keep_unit_weight) m.metadata.bulk_unit_weight_kN_m3.reset();
  if (m.metadata.bulk_unit_weight_kN_m3) *m.metadata.bulk_unit_weight_kN_m3 *= c.unit_weight_scale;
  const MeasuredData data = testing::through_files(m.record, m.metadata, "diag");

  std::vector<Record> replicates;
  std::vector<double> unit_weights;
  for (int k = 1; k <= kReplicates; ++k) {
    replicates.push_back(testing::surrogate_run({}, static_cast<std::uint64_t>(k)));
    unit_weights.push_back(testing::surrogate_unit_weight_kN_m3({}, static_cast<std::uint64_t>(k)));
  }
  const ReplicateSpread unit_weight = replicate_spread(unit_weights);
  Outcome out;
  out.aligned = align_for_comparison(data, replicates);
  DiagnosisInput in;
  in.aligned = &out.aligned;
  in.metadata = data.metadata;
  in.simulated_bulk_unit_weight_kN_m3 = unit_weight.mean;
  in.simulated_bulk_unit_weight_scatter_kN_m3 = unit_weight.next_sigma;
  in.candidates = c.candidates;
  // a run's pile: the reference seed, or the confirmation pile's (seed=N, none of the
  // replicates' seeds 1-6 nor the truth's)
  in.simulator = [&c](std::vector<std::string> overrides) {
    if (c.on_simulate) c.on_simulate(overrides);
    std::uint64_t seed = 1;
    if (!overrides.empty() && overrides.front().rfind("seed=", 0) == 0) {
      seed = std::stoull(overrides.front().substr(5));
      overrides.erase(overrides.begin());
    }
    return testing::surrogate_run(testing::parameters_from_overrides(overrides), seed);
  };
  in.confirmation_piles = {{"seed=101"}, {"seed=102"}, {"seed=103"}};
  in.prepare_runs = c.prepare_runs;
  out.diagnosis = diagnose(in, options);
  if (std::getenv("BUCKETDEM_DEBUG_DIAGNOSIS")) {
    DiagnosisReportInput report{"m.csv", {}, &out.aligned, &out.diagnosis};
    std::fprintf(stderr, "%s\n", diagnosis_json(report).dump(1).c_str());
  }
  return out;
}

void expect_gain(const Diagnosis& d) {
  for (Component c : {Component::horizontal, Component::vertical}) {
    const ErrorCell* e = whole_record(d, c);
    ASSERT_NE(e, nullptr);
    if (e->baseline_rmse_N > 6.0) {  // a component the effect changed (chaos is 2.5-4 N)
      EXPECT_LT(e->extended_rmse_N, 0.6 * e->baseline_rmse_N) << component_name(c);
    }
  }
}

double away_from(SeededRandom& draw, double centre, double min_step, double max_step) {
  return centre + draw.sign() * draw.uniform(min_step, max_step);
}

TEST(Diagnosis, NullCaseFindsNoSignificantDiscrepancy) {
  const Outcome o = run_case({});
  EXPECT_EQ(o.diagnosis.verdict, Verdict::no_significant_discrepancy) << diagnosis_summary(o.diagnosis);
  EXPECT_TRUE(o.diagnosis.effects.empty());
  EXPECT_EQ(o.diagnosis.runs_spent, 0) << "nothing to explain, nothing simulated";
}

TEST(Diagnosis, FindsAHiddenInstrumentalEffect) {
  SeededRandom draw(2024);
  const char* effects[] = {"sensor_gain", "time_lag", "sensor_offset"};
  for (int trial = 0; trial < 3; ++trial) {
    const std::string effect = effects[trial];
    // magnitudes well above the chaos: gain 8-15 %, lag 0.2-0.28 s, offset 8-15 N.
    // The replicates follow the measured path, so they are aligned by it and a lag
    // shows only in the forces, as lag x dF/dt (~29 N/s rms on the surrogate): 0.16 s
    // gave 4.8 N rms against its 3.7 N of chaos (measured), too little for the 40 %
    // gain asked below; 0.2-0.28 s gives 1.6-2.2x the chaos
    double value = effect == "sensor_gain" ? away_from(draw, 1.0, 0.08, 0.15)
                   : effect == "time_lag"  ? away_from(draw, 0.0, 0.2, 0.28)
                                           : away_from(draw, 0.0, 8.0, 15.0);
    Case c;
    const std::string text = effect == "sensor_offset" ? "sensor_offset.fz=" : effect + "=";
    c.instrumental.push_back(parse_effect_assignment(text + std::to_string(value)));
    const Outcome o = run_case(c);
    const Diagnosis& d = o.diagnosis;
    SCOPED_TRACE(effect + " = " + std::to_string(value) + "\n" + diagnosis_summary(d));
    EXPECT_EQ(d.verdict, Verdict::cause_found);
    ASSERT_FALSE(d.effects.empty());
    EXPECT_EQ(d.effects.front().effect, effect);
    EXPECT_FALSE(d.ambiguity.has_value());
    const ParameterEstimate* p = estimate(d.effects.front(), effect == "sensor_offset" ? "sensor_offset.fz" : effect);
    ASSERT_NE(p, nullptr);
    EXPECT_NEAR(p->value, value, 4.0 * p->sigma);
    EXPECT_LT(p->sigma, effect == "sensor_gain" ? 0.02 : effect == "time_lag" ? 0.05 : 2.0);
    expect_gain(d);
    // the report states each screened parameter's detection limit: min_significance sigma
    const DiagnosisReportInput report{"m.csv", {}, &o.aligned, &d};
    const std::string json = scene::json_text(diagnosis_json(report));
    for (const CandidateResult& r : d.screening)
      if (r.fit && r.effect == effect)
        for (const ParameterEstimate& q : r.fit->parameters) {
          EXPECT_NE(json.find("\"named_beyond\": " + scene::Json(3.0 * q.sigma).dump()), std::string::npos)
              << q.name << " sigma " << q.sigma;
        }
    EXPECT_NE(diagnosis_markdown(report, {}).find("named beyond"), std::string::npos);
  }
}

// The shipped rig measurement's situation: an offset of a few N on the vertical cell, 4-6x
// the noise in the quiet approach and under the chaos (2.5 N) once the bucket cuts, in a dig
// that also differs by something the candidates do not hold (a bucket friction of 45 deg, the
// friction not screened). The whole record's RMS then barely moves with the offset; the
// approach's, in units of its own scatter, stands out and falls to the noise.
TEST(Diagnosis, AnOffsetSeenOnlyInTheQuietApproachIsNamed) {
  SeededRandom draw(31);
  const double offset = away_from(draw, 0.0, 2.0, 3.0);
  Case c;
  c.truth.friction_deg = 45.0;
  c.truth_overrides = {"contact.particle_bucket.friction_deg=45"};
  c.instrumental.push_back(parse_effect_assignment("sensor_offset.fz=" + std::to_string(offset)));
  c.candidates = {"sensor_offset", "time_lag", "spikes"};
  const Outcome o = run_case(c);
  const Diagnosis& d = o.diagnosis;
  SCOPED_TRACE("offset " + std::to_string(offset) + " N\n" + diagnosis_summary(d));
  const NamedEffect* n = named(d, "sensor_offset");
  ASSERT_NE(n, nullptr);
  const ParameterEstimate* p = estimate(*n, "sensor_offset.fz");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, offset, 4.0 * p->sigma);
  EXPECT_LT(p->sigma, 0.5);
  // by the whole record's RMS alone it would not be named
  DiagnosisOptions whole_record_only;
  whole_record_only.min_cell_standout = INFINITY;
  const Outcome w = run_case(c, whole_record_only);
  EXPECT_EQ(named(w.diagnosis, "sensor_offset"), nullptr) << diagnosis_summary(w.diagnosis);
}

TEST(Diagnosis, FindsAHiddenPhysicalEffectByResimulation) {
  SeededRandom draw(77);
  const double friction = away_from(draw, 35.0, 6.0, 10.0);
  Case c;
  c.truth.friction_deg = friction;
  c.truth_overrides = {"contact.particle_bucket.friction_deg=" + std::to_string(friction)};
  const Outcome o = run_case(c);
  const Diagnosis& d = o.diagnosis;
  SCOPED_TRACE("friction " + std::to_string(friction) + "\n" + diagnosis_summary(d));
  EXPECT_EQ(d.verdict, Verdict::cause_found);
  ASSERT_FALSE(d.effects.empty());
  EXPECT_EQ(d.effects.front().effect, "interface_friction");
  const ParameterEstimate* p = estimate(d.effects.front(), "interface_friction");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, friction, 4.0 * p->sigma);
  EXPECT_LT(p->sigma, 1.5) << "deg";
  EXPECT_EQ(d.effects.front().evidence.component, Component::horizontal);
  EXPECT_GT(d.runs_spent, 0);
  expect_gain(d);
}

const DetectionLimit* limit_of(const Diagnosis& d, const std::string& parameter) {
  for (const DetectionLimit& l : d.detection_limits)
    if (l.parameter == parameter) return &l;
  return nullptr;
}

// The detection limits of a null measurement, physical ones by their probes: an effect well
// inside its limit is not named, and the surrogate's hidden friction of the test above
// (6-10 deg from the model's) lies beyond the friction's limit
TEST(Diagnosis, DetectionLimitsBoundWhatCanBeNamed) {
  DiagnosisOptions with_limits;
  with_limits.detection_limits = true;
  const Outcome null = run_case({}, with_limits);
  const Diagnosis& d = null.diagnosis;
  SCOPED_TRACE(diagnosis_summary(d));
  EXPECT_EQ(d.verdict, Verdict::no_significant_discrepancy);
  for (const char* p : {"sensor_gain", "sensor_offset.fx", "sensor_offset.fz", "interface_friction", "density",
                        "particle_size", "rolling_resistance", "bin_width"}) {
    const DetectionLimit* l = limit_of(d, p);
    ASSERT_NE(l, nullptr) << p;
    EXPECT_GT(l->limit, 0.0) << p;
  }
  const DetectionLimit& friction = *limit_of(d, "interface_friction");
  EXPECT_LT(friction.limit, 6.0) << "deg";
  EXPECT_FALSE(friction.whole_range);
  const DetectionLimit& gain = *limit_of(d, "sensor_gain");
  Case small;
  small.instrumental.push_back(parse_effect_assignment("sensor_gain=" + std::to_string(1.0 + 0.3 * gain.limit)));
  const Outcome o = run_case(small);
  EXPECT_EQ(named(o.diagnosis, "sensor_gain"), nullptr) << "a gain at 0.3 of its limit\n"
                                                       << diagnosis_summary(o.diagnosis);
  // without the option, the physical candidates are not screened and their limits are missing
  const Outcome plain = run_case({});
  EXPECT_EQ(limit_of(plain.diagnosis, "interface_friction"), nullptr);
  EXPECT_NE(limit_of(plain.diagnosis, "sensor_gain"), nullptr);
  EXPECT_FALSE(plain.diagnosis.limits_missing.empty());
}

// A lag the fit runs to the edge of its range (max_lag_s) is not named: the fit would have gone
// further, so the value is no measurement of a lag
TEST(Diagnosis, ALagFittedAtTheEdgeOfItsRangeIsNotNamed) {
  Case c;
  c.instrumental.push_back(parse_effect_assignment("time_lag=0.5"));
  c.candidates = {"time_lag"};
  const Outcome o = run_case(c);
  const Diagnosis& d = o.diagnosis;
  SCOPED_TRACE(diagnosis_summary(d));
  EXPECT_EQ(named(d, "time_lag"), nullptr);
  EXPECT_TRUE(std::any_of(d.messages.begin(), d.messages.end(), [](const std::string& m) {
    return m.find("edge of its range") != std::string::npos;
  }));
  Case within;
  within.instrumental.push_back(parse_effect_assignment("time_lag=0.22"));
  within.candidates = {"time_lag"};
  EXPECT_NE(named(run_case(within).diagnosis, "time_lag"), nullptr) << "a lag inside the range is named";
}

// A parameter whose fits lie at a bound of its range has an unbounded sigma: its detection
// limit is reported as the whole range, never as a number "within inf"
TEST(Diagnosis, AnUnboundedDetectionLimitIsReportedAsTheWholeRange) {
  Case c;
  c.candidates = {"sensor_gain"};
  const Outcome o = run_case(c);
  Diagnosis d = o.diagnosis;
  d.detection_limits.push_back(
      {"time_lag", "time_lag", "s", 0.0, std::numeric_limits<double>::infinity(), true});
  const std::string summary = diagnosis_summary(d);
  EXPECT_EQ(summary.find("inf"), std::string::npos) << summary;
  EXPECT_NE(summary.find("time_lag: no value in the range a fit may take can be told"), std::string::npos) << summary;
  const std::string markdown = diagnosis_markdown(DiagnosisReportInput{"m.csv", {}, &o.aligned, &d}, {});
  EXPECT_EQ(markdown.find("within inf"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("- time_lag: no value in the range"), std::string::npos) << markdown;
}

// Every run a diagnosis spends is announced in a batch before it is simulated (the
// screening's at once), so that an executor can make them side by side; the diagnosis is
// the same with the batches as without.
TEST(Diagnosis, EveryRunIsAnnouncedInABatchBeforeItIsSimulated) {
  Case c;
  c.truth.friction_deg = 43.0;
  c.truth_overrides = {"contact.particle_bucket.friction_deg=43"};
  c.candidates = {"sensor_offset", "interface_friction", "rolling_resistance"};
  const Outcome plain = run_case(c);
  std::set<std::vector<std::string>> announced;
  std::size_t largest = 0, batches = 0, calls = 0, unannounced = 0;
  c.prepare_runs = [&](const std::vector<std::vector<std::string>>& batch) {
    largest = std::max(largest, batch.size());
    ++batches;
    announced.insert(batch.begin(), batch.end());
  };
  c.on_simulate = [&](const std::vector<std::string>& overrides) {
    ++calls;
    if (!announced.contains(overrides)) ++unannounced;
  };
  const Outcome batched = run_case(c);
  EXPECT_GT(calls, 0u);
  EXPECT_EQ(unannounced, 0u) << "of " << calls << " simulator calls";
  EXPECT_GE(largest, 4u) << "the screening's probes of two physical candidates, in one batch";
  EXPECT_GE(batches, 2u) << "the screening and the confirmation";
  ASSERT_EQ(plain.diagnosis.runs_spent, batched.diagnosis.runs_spent);
  const DiagnosisReportInput a{"m.csv", {}, &plain.aligned, &plain.diagnosis};
  const DiagnosisReportInput b{"m.csv", {}, &batched.aligned, &batched.diagnosis};
  EXPECT_EQ(diagnosis_json(a).dump(), diagnosis_json(b).dump());
}

// The paper's case: the model's particles are larger than the real ones; the
// cause shows in the vertical force during penetration.
TEST(Diagnosis, PapersCaseSmallerRealParticlesShowInPenetrationVerticalForce) {
  SeededRandom draw(3);
  const double scale = draw.uniform(0.4, 0.65);  // real D50 over the model's
  Case c;
  c.truth.size_scale = scale;
  c.truth_overrides = {"soil.size_scale=" + std::to_string(scale)};
  const Outcome o = run_case(c);
  const Diagnosis& d = o.diagnosis;
  SCOPED_TRACE("size scale " + std::to_string(scale) + "\n" + diagnosis_summary(d));
  ASSERT_FALSE(d.effects.empty());
  const NamedEffect& n = d.effects.front();
  EXPECT_EQ(n.effect, "particle_size");
  EXPECT_EQ(n.evidence.phase, Phase::penetration);
  EXPECT_EQ(n.evidence.component, Component::vertical);
  EXPECT_GT(n.evidence.mean_residual_N, 0.0)
      << "the model's larger particles push up too hard: measured - simulated is positive (less negative)";
  const ParameterEstimate* p = estimate(n, "particle_size");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, scale, 4.0 * p->sigma);
  EXPECT_LT(p->sigma, 0.1);
  for (const ErrorCell& e : d.errors)
    if (e.phase == Phase::penetration && e.component == Component::vertical) {
      EXPECT_GT(e.gain_percent(), 40.0);
    }
}

TEST(Diagnosis, FindsTwoEffectsAtOnce) {
  SeededRandom draw(11);
  const double friction = away_from(draw, 35.0, 6.0, 10.0);
  const double offset = away_from(draw, 0.0, 8.0, 15.0);
  Case c;
  c.truth.friction_deg = friction;
  c.truth_overrides = {"contact.particle_bucket.friction_deg=" + std::to_string(friction)};
  c.instrumental.push_back(parse_effect_assignment("sensor_offset.fz=" + std::to_string(offset)));
  const Outcome o = run_case(c);
  const Diagnosis& d = o.diagnosis;
  SCOPED_TRACE(diagnosis_summary(d));
  const NamedEffect* f = named(d, "interface_friction");
  const NamedEffect* s = named(d, "sensor_offset");
  ASSERT_NE(f, nullptr);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(d.effects.size(), 2u);
  EXPECT_NEAR(estimate(*f, "interface_friction")->value, friction, 4.0 * estimate(*f, "interface_friction")->sigma);
  EXPECT_NEAR(estimate(*s, "sensor_offset.fz")->value, offset, 4.0 * estimate(*s, "sensor_offset.fz")->sigma);
  expect_gain(d);
}

// A load-cell gain and a denser soil both scale every force. Without the pile's
// measured unit weight the diagnosis must say so and pick neither; with it, the
// unit weight decides.
TEST(Diagnosis, GainAndDensityAreAmbiguousUntilTheUnitWeightIsKnown) {
  Case c;
  c.truth.density_kg_m3 = 2760.0;  // +15 %
  c.truth_overrides = {"soil.density_kg_m3=2760"};
  c.keep_unit_weight = false;
  const Outcome blind = run_case(c);
  SCOPED_TRACE(diagnosis_summary(blind.diagnosis));
  ASSERT_TRUE(blind.diagnosis.ambiguity.has_value());
  const std::vector<std::string>& tied = blind.diagnosis.ambiguity->effects;
  EXPECT_NE(std::find(tied.begin(), tied.end(), "density"), tied.end());
  EXPECT_NE(std::find(tied.begin(), tied.end(), "sensor_gain"), tied.end());
  EXPECT_NE(blind.diagnosis.ambiguity->message.find("bulk unit weight"), std::string::npos);

  c.keep_unit_weight = true;
  const Outcome informed = run_case(c);
  SCOPED_TRACE(diagnosis_summary(informed.diagnosis));
  EXPECT_FALSE(informed.diagnosis.ambiguity.has_value());
  ASSERT_FALSE(informed.diagnosis.effects.empty());
  EXPECT_EQ(informed.diagnosis.effects.front().effect, "density");
  const ParameterEstimate* p = estimate(informed.diagnosis.effects.front(), "density");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, 2760.0, 4.0 * p->sigma);
  EXPECT_NE(informed.diagnosis.effects.front().decided_by.find("unit weight"), std::string::npos);

  // and a true gain with the unit weight known is a gain, not density
  Case g;
  g.instrumental.push_back(parse_effect_assignment("sensor_gain=1.15"));
  const Outcome gain = run_case(g);
  SCOPED_TRACE(diagnosis_summary(gain.diagnosis));
  ASSERT_FALSE(gain.diagnosis.effects.empty());
  EXPECT_EQ(gain.diagnosis.effects.front().effect, "sensor_gain");
}

// A proxy: with the tie rule widened so that every acceptable candidate ties with the best,
// a hidden load-cell gain ties with the lag and the offset that mimic parts of it. Fitted
// together, only the gain stays significant, and it is named; without the joint fit the
// diagnosis can only report the tie (what the fine small dig's gain of 1.34 met: a spurious
// lag of 0.12 s had the larger BIC gain, docs/analysis.md).
TEST(Diagnosis, ATieIsDecidedByFittingTheTiedCandidatesTogether) {
  Case c;
  c.instrumental.push_back(parse_effect_assignment("sensor_gain=1.12"));
  c.candidates = {"sensor_gain", "time_lag", "sensor_offset"};
  DiagnosisOptions wide;
  wide.ambiguity_rms_fraction = 10.0;  // every acceptable candidate is a tie
  const Outcome joint = run_case(c, wide);
  SCOPED_TRACE(diagnosis_summary(joint.diagnosis));
  EXPECT_FALSE(joint.diagnosis.ambiguity.has_value());
  ASSERT_FALSE(joint.diagnosis.effects.empty());
  EXPECT_EQ(joint.diagnosis.effects.front().effect, "sensor_gain");
  EXPECT_NE(joint.diagnosis.effects.front().decided_by.find("joint fit"), std::string::npos);

  wide.resolve_ties_jointly = false;
  const Outcome plain = run_case(c, wide);
  SCOPED_TRACE(diagnosis_summary(plain.diagnosis));
  ASSERT_TRUE(plain.diagnosis.ambiguity.has_value()) << "the widened rule must make a tie for the test to mean anything";
  EXPECT_GE(plain.diagnosis.ambiguity->effects.size(), 2u);
}

// The measured pile is 25 % looser than every simulated one (the real small dig's truth pile
// was 2.5 sigma loose), and the hidden effect is a load-cell offset, which claims nothing
// about the unit weight: the offset is named, and the disagreement is reported, not held
// against it. Density, which does claim a unit weight, stays held to it.
TEST(Diagnosis, ALooseMeasuredPileDoesNotRejectAnEffectThatClaimsNoUnitWeight) {
  Case c;
  c.instrumental.push_back(parse_effect_assignment("sensor_offset.fz=12"));
  c.unit_weight_scale = 0.75;
  const Outcome o = run_case(c);
  const Diagnosis& d = o.diagnosis;
  SCOPED_TRACE(diagnosis_summary(d));
  const NamedEffect* n = named(d, "sensor_offset");
  ASSERT_NE(n, nullptr);
  const ParameterEstimate* p = estimate(*n, "sensor_offset.fz");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, 12.0, 4.0 * p->sigma);
  bool reported = false;
  for (const std::string& m : d.messages) {
    reported = reported || m.find("unit weight agrees with no candidate") != std::string::npos;
    EXPECT_EQ(m.find("rejected sensor_offset"), std::string::npos) << m;
  }
  EXPECT_TRUE(reported);
  EXPECT_EQ(named(d, "density"), nullptr);
}

TEST(Diagnosis, SpikesAreNamedAndRemoved) {
  Case c;
  c.spikes = 25;
  const Outcome o = run_case(c);
  SCOPED_TRACE(diagnosis_summary(o.diagnosis));
  EXPECT_EQ(o.diagnosis.verdict, Verdict::cause_found);
  ASSERT_NE(named(o.diagnosis, "spikes"), nullptr);
  EXPECT_GE(named(o.diagnosis, "spikes")->parameters.front().value, 20.0);
  EXPECT_EQ(o.diagnosis.effects.size(), 1u) << "after removal the forces agree: nothing else is named";
}

// Two spikes, too few for the count of replaced samples to stand out of what noise makes,
// but larger than anything the model's own runs show at those times: named. With that rule
// off they are not (so the rule, not the count, names them).
TEST(Diagnosis, TwoSpikesBeyondTheModelsOwnTransientsAreNamed) {
  Case c;
  c.spikes = 2;
  const Outcome o = run_case(c);
  SCOPED_TRACE(diagnosis_summary(o.diagnosis));
  EXPECT_EQ(o.aligned.spikes_beyond_model, 2u);
  ASSERT_NE(named(o.diagnosis, "spikes"), nullptr);
  DiagnosisOptions count_only;
  count_only.min_spikes_beyond_model = 1000;
  const Outcome counted = run_case(c, count_only);
  EXPECT_EQ(named(counted.diagnosis, "spikes"), nullptr) << diagnosis_summary(counted.diagnosis);
  // and the null case's record (noise only) has none beyond the model
  EXPECT_EQ(run_case({}).aligned.spikes_beyond_model, 0u);
}

TEST(Diagnosis, WithoutASimulatorPhysicalCandidatesAreSkippedWithAMessage) {
  Case c;
  c.truth.friction_deg = 45.0;
  c.truth_overrides = {"contact.particle_bucket.friction_deg=45"};
  const Outcome reference = run_case(c);
  DiagnosisInput in;
  in.aligned = &reference.aligned;
  const Diagnosis d = diagnose(in);
  EXPECT_EQ(d.runs_spent, 0);
  for (const CandidateResult& r : d.screening)
    if (r.kind == EffectKind::physical) {
      EXPECT_NE(r.status.find("needs re-simulation"), std::string::npos) << r.effect;
    }
  EXPECT_NE(d.verdict, Verdict::no_significant_discrepancy);
}

}  // namespace
}  // namespace analysis
