// Tests that hide an effect (issue 4), on real simulations of HIDDEN_SCENE
// (scenes/small-dig.yaml, or scenes/small-dig-fine.yaml for label hidden_fine):
// a seeded generator that the analysis never sees draws the effect's magnitude,
// `bucketdem synthesize` makes the "measurement" from a truth run on its own pile
// (seed 11, noise 0.5 N, two spikes), and `bucketdem diagnose` against six baseline
// replicates (pile seeds 1-6) must name the hidden cause, fit its size and lower the
// error. The diagnoses share one directory of re-simulations (the probes are the same
// for every measurement, the path being prescribed), so the tests run one at a time.
//
// The series_* tests do what one record of this dig cannot (docs/analysis.md, "A series of
// records"): a lab's series of ten digs of the same rig, each on its own pile (truth seeds
// 11-20), diagnosed together against ten baselines (seeds 1-10), the physical candidates
// probed on five of them.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "../app/run_binary.h"

namespace {

namespace fs = std::filesystem;
using app_test::run;

const fs::path kWork(HIDDEN_WORK_DIR);
const std::string kScene = std::string(BUCKETDEM_SOURCE_DIR) + "/scenes/" + HIDDEN_SCENE;
const int kTruthSeed = 11;
// baseline piles: with 3 the prediction band is 5.2 std wide and its std a guess (three
// small-dig piles, seeds 1-3, happened to agree on the payload within 2.3 N; seeds 1-6 spread 15 N)
constexpr int kReplicates = 6;
// the catalogue screened in CI: every instrumental effect and the physical one whose
// probes share the baseline pile (particle_size needs piles of its own: label long)
const char* kCandidates = "interface_friction,sensor_gain,sensor_offset,time_lag,spikes";

// The draws' ranges and the tolerances (justified in docs/analysis.md, "Tests that hide an
// effect", from the replicates' scatter measured on this scene).
constexpr double kGainRange[2] = {1.15, 1.35};
constexpr double kGainTolerance = 0.05;
constexpr double kFrictionRange[2] = {15.0, 22.0};  // deg
constexpr double kFrictionTolerance_deg = 5.0;
constexpr double kOffsetRange[2] = {15.0, 30.0};  // N
constexpr double kOffsetTolerance_N = 8.0;
constexpr double kMinGain = 0.10;  // the extended model's whole-record RMSE at least 10 % lower
// the series: records and baselines (seeds 1-6 are the single-record tests' baselines), probe
// piles, and the friction's range: a ten-record series names a bucket friction of 12-16 deg
// within 5 deg and lowers fx's error (measured: 12 -> 16.6 +- 3.8, 15 -> 17.7 +- 3.4, with fx's
// error 62-63 % lower); at 18 deg it fits 18.1 +- 3.5 but fx's error does not fall (the
// confirmation runs' own chaos), at 21 deg the series lies within the band, and below 12 deg
// the response flattens (5 and 15 deg differ by 21 N in the penetration's fx, the series'
// chaos is 13 N): 10 deg is fitted as 16.6
constexpr int kSeriesRecords = 10;
constexpr int kSeriesReplicates = 10;
// five, not six, to keep CI under 20 min (measured on the test's series: six piles 17.1 +- 3.5
// deg, five 17.5 +- 3.2, four 18.7 +- 3.6 for the hidden 15.9; each pile costs 4 runs)
constexpr int kSeriesProbePiles = 5;
constexpr double kSeriesFrictionRange[2] = {12.0, 16.0};  // deg

std::string path(const fs::path& p) { return p.string(); }

// diagnosis.json as written by `bucketdem diagnose` (a discarded value when missing or broken:
// the test then fails on its keys)
nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in, nullptr, false);
}

std::string common() { return " --cache " + path(kWork / "cache") + " --threads 1"; }

// The hidden magnitude: from the test's own seeded generator, uniform in [lo, hi].
double secret_draw(std::uint64_t secret, double lo, double hi) {
  std::mt19937_64 generator(secret);
  return std::uniform_real_distribution<double>(lo, hi)(generator);
}

std::string baseline_runs(int replicates = kReplicates) {
  std::string runs;
  for (int k = 1; k <= replicates; ++k) runs.append(" ").append(path(kWork / "base-").append(std::to_string(k)));
  return runs;
}

void make_baselines(int first, int last, const std::string& scene = kScene, const fs::path& work = kWork) {
  for (int k = first; k <= last; ++k) {
    const fs::path dir = work / ("base-" + std::to_string(k));
    const app_test::Result r =
        run("run " + scene + " --set seed=" + std::to_string(k) + " --out " + path(dir) + " --quiet --force" + common());
    ASSERT_EQ(r.code, 0) << r.output;
  }
}

// No verdict names an effect whose confirmation on new piles made an error worse: every
// effect the fit chose (not the spikes, which preprocessing finds) ends with a confirmation
// of the last term tried that holds, with no cell worse
void expect_every_named_effect_confirmed(const nlohmann::json& diagnosis) {
  ASSERT_TRUE(diagnosis.is_object() && diagnosis.contains("effects") && diagnosis.contains("confirmations"));
  for (const nlohmann::json& e : diagnosis["effects"]) {
    const std::string effect = e["effect"].get<std::string>();
    const nlohmann::json* last = nullptr;
    for (const nlohmann::json& c : diagnosis["confirmations"])
      if (c["effect"].get<std::string>() == effect) last = &c;
    if (effect == "spikes" || e["ambiguous"].get<bool>() || !last) continue;
    EXPECT_TRUE((*last)["confirmed"].get<bool>()) << effect << ": " << (*last)["reason"].get<std::string>();
    for (const nlohmann::json& cell : (*last)["cells"])
      EXPECT_FALSE(cell["worse"].get<bool>()) << effect << " makes the " << cell["phase"].get<std::string>() << " "
                                              << cell["component"].get<std::string>() << " error worse";
  }
}

// a diagnosis's diagnosis.json, its named effects checked against their confirmations
nlohmann::json read_diagnosis(const fs::path& out) {
  const nlohmann::json diagnosis = read_json(out / "diagnosis.json");
  expect_every_named_effect_confirmed(diagnosis);
  return diagnosis;
}

// synthesize (a truth run per distinct set of physical effects) then diagnose; returns diagnosis.json
nlohmann::json synthesize_and_diagnose(const std::string& name, const std::vector<std::string>& effects,
                                   const std::string& truth_run, int spikes = 2,
                                   const std::string& candidates = kCandidates, int truth_seed = kTruthSeed) {
  const fs::path measured = kWork / "measured" / (name + ".csv");
  std::string effect_args;
  for (const std::string& e : effects) effect_args += " --effect " + e;
  const app_test::Result s = run("synthesize --scene " + kScene + " --seed " + std::to_string(truth_seed) + effect_args +
                                 " --noise-N 0.5 --spikes " + std::to_string(spikes) + " --out " + path(measured) + " --truth-run " +
                                 path(kWork / truth_run) + common());
  EXPECT_EQ(s.code, 0) << s.output;
  const fs::path out = kWork / "diagnose" / name;
  const app_test::Result d = run("diagnose --measured " + path(measured) + " --runs" + baseline_runs() + " --scene " +
                                 kScene + " --candidates " + candidates + " --out " + path(out) + " --runs-dir " +
                                 path(kWork / "runs") + common());
  EXPECT_EQ(d.code, 0) << d.output;
  std::printf("%s: %s", name.c_str(), d.output.c_str());
  return read_diagnosis(out);
}

// Where a series is made and diagnosed: the scene, the work directory (baselines base-1..,
// measured/, diagnose/, runs/ in it; the piles in the one cache of all), the baselines, the
// probe piles and the candidates
struct SeriesSetup {
  std::string scene = kScene;
  fs::path work = kWork;
  int replicates = kSeriesReplicates;
  int probe_piles = kSeriesProbePiles;
  int probe_extensions = 1;  // the command's default
  std::string candidates = kCandidates;
  int first_truth_seed = kTruthSeed;
};

// The series: kSeriesRecords synthesized records (truth seeds 11, 12, ..., each with its own
// noise and spikes), one truth run per seed and set of physical effects (truth_run-SEED),
// diagnosed together against the setup's baselines
nlohmann::json synthesize_series_and_diagnose(const std::string& name, const std::vector<std::string>& effects,
                                          const std::string& truth_run, int spikes = 2,
                                          const SeriesSetup& setup = {}) {
  std::string effect_args, measured;
  for (const std::string& e : effects) effect_args += " --effect " + e;
  for (int k = 0; k < kSeriesRecords; ++k) {
    const std::string seed = std::to_string(setup.first_truth_seed + k);
    const fs::path csv = setup.work / "measured" / (name + "-" + seed + ".csv");
    const app_test::Result s =
        run("synthesize --scene " + setup.scene + " --seed " + seed + effect_args + " --noise-N 0.5 --spikes " +
            std::to_string(spikes) + " --out " + path(csv) + " --truth-run " +
            path(setup.work / (truth_run + "-" + seed)) + common());
    EXPECT_EQ(s.code, 0) << s.output;
    measured.append(" ").append(path(csv));
  }
  std::string runs;
  for (int k = 1; k <= setup.replicates; ++k) runs.append(" ").append(path(setup.work / ("base-" + std::to_string(k))));
  const fs::path out = setup.work / "diagnose" / name;
  const app_test::Result d = run("diagnose --measured" + measured + " --runs" + runs + " --scene " + setup.scene +
                                 " --candidates " + setup.candidates + " --probe-piles " +
                                 std::to_string(setup.probe_piles) + " --probe-extensions " +
                                 std::to_string(setup.probe_extensions) + " --out " + path(out) + " --runs-dir " +
                                 path(setup.work / "runs") + common());
  EXPECT_EQ(d.code, 0) << d.output;
  std::printf("%s: %s", name.c_str(), d.output.c_str());
  return read_diagnosis(out);
}

// NAME=VALUE for --effect
std::string assignment(const std::string& name, double value) {
  std::string text = name;
  text += '=';
  text += std::to_string(value);
  return text;
}

std::vector<std::string> named_effects(const nlohmann::json& diagnosis) {
  std::vector<std::string> names;
  for (const nlohmann::json& e : diagnosis["effects"]) names.push_back(e["effect"].get<std::string>());
  return names;
}

// the fitted value of the named effect's parameter (the first, or the one called `parameter`);
// NaN, with a failure, when the effect was not named
double fitted(const nlohmann::json& diagnosis, const std::string& effect, const std::string& parameter = "") {
  for (const nlohmann::json& e : diagnosis["effects"])
    if (e["effect"].get<std::string>() == effect)
      for (const nlohmann::json& p : e["parameters"])
        if (parameter.empty() || p["name"].get<std::string>() == parameter) return p["value"].get<double>();
  ADD_FAILURE() << effect << " " << parameter << " not among the named effects";
  return std::nan("");
}

// the error of the whole record, per component: baseline and extended model
struct WholeError {
  double baseline_N = 0.0, extended_N = 0.0;
};
WholeError whole_error(const nlohmann::json& diagnosis, const std::string& component) {
  for (const nlohmann::json& e : diagnosis["errors"])
    if (e["phase"].get<std::string>() == "whole record" && e["component"].get<std::string>() == component)
      return {e["baseline_rmse_N"].get<double>(), e["extended_rmse_N"].get<double>()};
  ADD_FAILURE() << "no whole-record error for " << component;
  return {};
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// a hidden load-cell gain: named with the spikes, fitted within the tolerance, fx's error lower
void expect_gain_found(const nlohmann::json& d, double gain) {
  EXPECT_EQ(d["verdict"].get<std::string>(), "cause found");
  const std::vector<std::string> names = named_effects(d);
  EXPECT_TRUE(contains(names, "sensor_gain")) << "hidden: sensor_gain " << gain;
  EXPECT_TRUE(contains(names, "spikes"));
  EXPECT_NEAR(fitted(d, "sensor_gain"), gain, kGainTolerance) << "hidden gain " << gain;
  const WholeError fx = whole_error(d, "horizontal");
  EXPECT_LT(fx.extended_N, (1.0 - kMinGain) * fx.baseline_N);
}

// a hidden bucket friction with a vertical offset: both named and fitted within their
// tolerances, fz's error lower
void expect_friction_and_offset_found(const nlohmann::json& d, double friction, double offset) {
  const std::vector<std::string> names = named_effects(d);
  EXPECT_TRUE(contains(names, "interface_friction")) << "hidden: interface_friction " << friction;
  EXPECT_TRUE(contains(names, "sensor_offset")) << "hidden: sensor_offset.fz " << offset;
  EXPECT_NEAR(fitted(d, "interface_friction"), friction, kFrictionTolerance_deg);
  EXPECT_NEAR(fitted(d, "sensor_offset", "sensor_offset.fz"), offset, kOffsetTolerance_N);
  const WholeError fz = whole_error(d, "vertical");
  EXPECT_LT(fz.extended_N, (1.0 - kMinGain) * fz.baseline_N);
}

// a hidden bucket friction: named, fitted within the tolerance, fx's error lower
void expect_friction_found(const nlohmann::json& d, double friction) {
  EXPECT_EQ(d["verdict"].get<std::string>(), "cause found");
  EXPECT_TRUE(contains(named_effects(d), "interface_friction")) << "hidden: interface_friction " << friction;
  EXPECT_NEAR(fitted(d, "interface_friction"), friction, kFrictionTolerance_deg) << "hidden friction " << friction;
  const WholeError fx = whole_error(d, "horizontal");
  EXPECT_LT(fx.extended_N, (1.0 - kMinGain) * fx.baseline_N);
}

TEST(HiddenEffect, BaselineReplicates) { make_baselines(1, kReplicates); }

// the series' baselines beyond the single-record tests' six
TEST(HiddenEffect, SeriesBaselineReplicates) { make_baselines(kReplicates + 1, kSeriesReplicates); }

// No effect (noise only, no spikes): the truth differs from the baseline by its pile alone.
TEST(HiddenEffect, null_NoEffectIsNoSignificantDiscrepancy) {
  const nlohmann::json d = synthesize_and_diagnose("null", {}, "truth-plain", 0);
  EXPECT_EQ(d["verdict"].get<std::string>(), "no significant discrepancy");
  EXPECT_TRUE(named_effects(d).empty());
}

// Twenty null records, each on its own new pile (truth seeds 201-220, noise only), each
// diagnosed alone against the six baselines: an effect named in more than one of them (5 %)
// is a diagnosis that invents causes. (Before the confirmation on new piles, truth seed 206
// named a rolling resistance of 0.208 +- 0.034.)
TEST(HiddenEffect, rate_null_NoEffectIsNamedInMoreThanOneOfTwentyNullRecords) {
  int named = 0;
  std::string which;
  for (int seed = 201; seed <= 220; ++seed) {
    const std::string name = "null-" + std::to_string(seed);
    const nlohmann::json d = synthesize_and_diagnose(name, {}, "truth-" + name, 0, kCandidates, seed);
    if (named_effects(d).empty()) continue;
    ++named;
    which += " " + name + ":";
    for (const std::string& e : named_effects(d)) which += " " + e;
  }
  EXPECT_LE(named, 1) << which;
}

// A load-cell offset alone on one record: the fit must not name a time lag beside it (a lag
// at the edge of its range, 0.30 s, was once named next to a correct -6 N offset).
TEST(HiddenEffect, offset_alone_AnOffsetBringsNoTimeLag) {
  const nlohmann::json d = synthesize_and_diagnose("offset-alone", {"sensor_offset=-6"}, "truth-offset-alone", 0,
                                               kCandidates, 31);
  EXPECT_FALSE(contains(named_effects(d), "time_lag")) << "no lag was hidden";
}

// A load-cell gain, drawn in [1.15, 1.35] (a mis-set calibration factor), with two spikes.
TEST(HiddenEffect, instrumental_SensorGainIsFoundAndFitted) {
  const double gain = secret_draw(0x6a1e, kGainRange[0], kGainRange[1]);
  expect_gain_found(synthesize_and_diagnose("instrumental", {assignment("sensor_gain", gain)}, "truth-plain"), gain);
}

// Bucket-soil friction below the particles' 35 deg, drawn in [15, 22] deg: a physical
// effect, found by re-simulation and confirmed by a full run at the fitted value.
TEST(HiddenEffect, physical_InterfaceFrictionIsFoundAndFitted) {
  const double friction = secret_draw(0xf51c, kFrictionRange[0], kFrictionRange[1]);
  expect_friction_found(
      synthesize_and_diagnose("physical", {assignment("interface_friction", friction)}, "truth-friction"), friction);
}

// Two at once: the friction of the physical test and a vertical load-cell offset drawn
// in [15, 30] N (not tared).
TEST(HiddenEffect, pair_FrictionAndOffsetAreBothFound) {
  const double friction = secret_draw(0xf51c, kFrictionRange[0], kFrictionRange[1]);
  const double offset = secret_draw(0x0ff5, kOffsetRange[0], kOffsetRange[1]);
  const nlohmann::json d = synthesize_and_diagnose(
      "pair", {assignment("interface_friction", friction), assignment("sensor_offset.fz", offset)},
      "truth-friction");
  expect_friction_and_offset_found(d, friction, offset);
}

// Two instrumental effects at once, on the truth's plain pile: a load-cell gain (the
// instrumental test's range) and a vertical offset (the pair test's range), drawn from their
// own seeds. Forward selection must name both and fit both. The error: the vertical record,
// where both act, at least kMinGain lower; the horizontal one no higher (the gain's share of
// it is within the truth pile's own chaos, scaled by the gain: the fine small dig's
// penetration fx differs from pile to pile by 50 N rms, measured, docs/analysis.md).
TEST(HiddenEffect, gain_and_offset_BothAreFoundAndFitted) {
  const double gain = secret_draw(0x9a17, kGainRange[0], kGainRange[1]);
  const double offset = secret_draw(0x0ff7, kOffsetRange[0], kOffsetRange[1]);
  const nlohmann::json d = synthesize_and_diagnose(
      "gain_and_offset", {assignment("sensor_gain", gain), assignment("sensor_offset.fz", offset)}, "truth-plain");
  EXPECT_EQ(d["verdict"].get<std::string>(), "cause found");
  const std::vector<std::string> names = named_effects(d);
  EXPECT_TRUE(contains(names, "sensor_gain")) << "hidden: sensor_gain " << gain;
  EXPECT_TRUE(contains(names, "sensor_offset")) << "hidden: sensor_offset.fz " << offset;
  EXPECT_NEAR(fitted(d, "sensor_gain"), gain, kGainTolerance) << "hidden gain " << gain;
  EXPECT_NEAR(fitted(d, "sensor_offset", "sensor_offset.fz"), offset, kOffsetTolerance_N) << "hidden offset " << offset;
  const WholeError fz = whole_error(d, "vertical"), fx = whole_error(d, "horizontal");
  EXPECT_LT(fz.extended_N, (1.0 - kMinGain) * fz.baseline_N);
  EXPECT_LE(fx.extended_N, fx.baseline_N);
}

// The paper's case: the real gravel is finer than the model's (factor drawn in [0.6, 0.75]
// of the model's sizes); the cause must be particle_size, the gain in the vertical force
// while the bucket penetrates.
TEST(HiddenEffect, paper_case_SmallerParticlesAreFoundInThePenetrationsVerticalForce) {
  const double factor = secret_draw(0x5123, 0.6, 0.75);
  const nlohmann::json d = synthesize_and_diagnose("paper_case", {assignment("particle_size", factor)}, "truth-size",
                                               2, std::string(kCandidates) + ",particle_size");
  EXPECT_TRUE(contains(named_effects(d), "particle_size")) << "hidden: particle_size " << factor;
  EXPECT_NEAR(fitted(d, "particle_size"), factor, 0.15);
  for (const nlohmann::json& e : d["errors"]) {
    if (e["phase"].get<std::string>() == "penetration" && e["component"].get<std::string>() == "vertical") {
      EXPECT_GT(e["gain_percent"].get<double>(), 100.0 * kMinGain);
    }
  }
}

// A series of ten records with no effect (noise only, no spikes): their mean differs from the
// baselines' by the chaos of ten piles against ten, which the series' narrower band must hold.
TEST(HiddenEffect, series_null_NoEffectIsNoSignificantDiscrepancy) {
  const nlohmann::json d = synthesize_series_and_diagnose("series_null", {}, "truth-series-plain", 0);
  EXPECT_EQ(d["measured_records"].get<int>(), kSeriesRecords);
  EXPECT_EQ(d["verdict"].get<std::string>(), "no significant discrepancy");
  EXPECT_TRUE(named_effects(d).empty());
}

// A load-cell gain (the single-record test's range) with two spikes in each record, on the
// plain truth piles. These ten truth piles' forces run 0.075 s late against the ten
// baselines' by chance, so a lag alone also explains part of the gain (0.155 +- 0.029 s);
// fitted together, the gain stays beyond 3 sigma and the lag does not, and the gain is chosen.
// With the lag's pile scatter measured on single piles with weights learnt from every
// replicate (0.021 s), the lag stayed too and the diagnosis picked neither.
TEST(HiddenEffect, series_instrumental_SensorGainIsFoundInASeries) {
  const double gain = secret_draw(0x6a1f, kGainRange[0], kGainRange[1]);
  expect_gain_found(
      synthesize_series_and_diagnose("series_instrumental", {assignment("sensor_gain", gain)}, "truth-series-plain"),
      gain);
}

// A bucket friction drawn in [12, 16] deg, hidden in each record of the series: found by
// re-simulation (probed one step beyond 25 deg when the fit lands there), fitted within the
// single-record test's 5 deg, and the horizontal force's error lowered. It fails (label long):
// with the friction's pile scatter measured on the five baselines that taught no response
// (4.6 deg, against 2.1 deg on all ten), the fit lands on the probe at 25 deg, 25.0 +- 5.5 deg,
// is not 2 sigma out and is not extended. Ten records of 170 grains do not carry a friction
// 19 deg off the model's.
TEST(HiddenEffect, series_physical_InterfaceFrictionIsFoundInASeriesOfRecords) {
  const double friction = secret_draw(0x5e71, kSeriesFrictionRange[0], kSeriesFrictionRange[1]);
  expect_friction_found(synthesize_series_and_diagnose("series_physical",
                                                      {assignment("interface_friction", friction)},
                                                      "truth-series-friction"),
                        friction);
}

// Two at once in the series: that friction and a vertical load-cell offset (the pair test's
// range). It fails as series_physical does (label long): the offset is named (18.82 +- 0.46 N),
// the friction not (23.3 +- 9.6 deg for 15.9, probed at 15 deg too).
TEST(HiddenEffect, series_pair_FrictionAndOffsetAreBothFoundInASeries) {
  const double friction = secret_draw(0x5e71, kSeriesFrictionRange[0], kSeriesFrictionRange[1]);
  const double offset = secret_draw(0x0ff9, kOffsetRange[0], kOffsetRange[1]);
  const nlohmann::json d = synthesize_series_and_diagnose(
      "series_pair", {assignment("interface_friction", friction), assignment("sensor_offset.fz", offset)},
      "truth-series-friction");
  expect_friction_and_offset_found(d, friction, offset);
}

// The paper's case on the scene where it shows (scenes/small-dig-through.yaml, the small dig's
// path 50 mm higher, the blade through the pile; docs/analysis.md, "The paper's case"): the real
// gravel finer than the model's, by a factor drawn in [0.55, 0.7], in each of ten records on their
// own piles (truth seeds 31-40), against twenty baselines (seeds 1-20), probed on ten of them.
// On one record the pile scatter is as large as the effect; on this series the finer grains'
// upward push during penetration is about half the model's. particle_size must be named, fitted
// within 3 of its own sigmas (about 0.09: 0.27), and the penetration's vertical error lowered by
// kMinGain. About an hour of one core from nothing (label long). Measured: 0.608 +- 0.083 for
// the hidden 0.699, the penetration's vertical error 49 % lower.
TEST(HiddenEffect, series_paper_case_SmallerParticlesAreFoundInASeriesThroughThePile) {
  SeriesSetup through;
  through.scene = std::string(BUCKETDEM_SOURCE_DIR) + "/scenes/small-dig-through.yaml";
  through.work = kWork / "through";
  through.replicates = 20;
  through.probe_piles = 10;
  // the outward probe would be particle_size 0.5 on ten piles (1 300 grains, about 4 min a run
  // here): 40 min more for a fit that the probes at 0.6 and 1.3 already bracket
  through.probe_extensions = 0;
  through.candidates = "particle_size,sensor_gain,sensor_offset,time_lag,spikes";
  through.first_truth_seed = 31;
  make_baselines(1, through.replicates, through.scene, through.work);
  const double factor = secret_draw(0x5124, 0.55, 0.7);
  const nlohmann::json d = synthesize_series_and_diagnose("series_paper_case", {assignment("particle_size", factor)},
                                                      "truth-size", 2, through);
  EXPECT_EQ(d["verdict"].get<std::string>(), "cause found");
  EXPECT_TRUE(contains(named_effects(d), "particle_size")) << "hidden: particle_size " << factor;
  for (const nlohmann::json& e : d["effects"]) {
    if (e["effect"].get<std::string>() == "particle_size") {
      EXPECT_NEAR(e["parameters"][0]["value"].get<double>(), factor, 3.0 * e["parameters"][0]["sigma"].get<double>())
          << "hidden particle_size " << factor;
    }
  }
  bool penetration_seen = false;
  for (const nlohmann::json& e : d["errors"])
    if (e["phase"].get<std::string>() == "penetration" && e["component"].get<std::string>() == "vertical") {
      penetration_seen = true;
      EXPECT_GT(e["gain_percent"].get<double>(), 100.0 * kMinGain);
    }
  EXPECT_TRUE(penetration_seen);
}

// A campaign (docs/analysis.md, "A campaign of several series"): one record of each of three
// series of the small dig (the dig along the floor, through the pile, and on a taller pile,
// each against six baselines of its own scene) hides the same rolling resistance between
// grains, drawn in [0.18, 0.24]: past the detection limit of three records of the small dig
// (0.17) and under one record's (0.26-0.30; docs/analysis.md, "Detection limits"). The record of
// the first series alone must not name it; the campaign must name it as shared, within 3 of its
// sigmas, confirmed on new piles of every scene with no cell worse. About 10 min of one core
// from nothing (label long). It fails: for the hidden 0.191 the records fit 0.037 +- 0.089,
// 0.169 +- 0.107 and 0.032 +- 0.128, jointly 0.035 +- 0.056 (delta chi2 0.27): each fit lies
// under the truth, which is beyond the outermost probe (0.15).
TEST(HiddenEffect, campaign_physical_ARollingResistanceNoOneRecordShowsIsNamedByThreeSeries) {
  struct Series {
    std::string name;
    std::string scene;
    fs::path work;
  };
  const std::string scenes = std::string(BUCKETDEM_SOURCE_DIR) + "/scenes/";
  const std::vector<Series> series = {{"floor", kScene, kWork},
                                      {"through", scenes + "small-dig-through.yaml", kWork / "through"},
                                      {"tall", scenes + "small-dig-tall.yaml", kWork / "tall"}};
  const double rolling = secret_draw(0xca3f, 0.18, 0.24);
  const std::string candidates = "rolling_resistance,sensor_gain,sensor_offset,time_lag,spikes";
  std::string records;
  for (const Series& s : series) {
    if (s.work != kWork) make_baselines(1, kReplicates, s.scene, s.work);  // the floor's: hidden.baseline
    const fs::path csv = s.work / "measured" / "campaign_physical.csv";
    const app_test::Result r = run("synthesize --scene " + s.scene + " --seed " + std::to_string(kTruthSeed) +
                                   " --effect " + assignment("rolling_resistance", rolling) +
                                   " --noise-N 0.5 --spikes 2 --out " + path(csv) + " --truth-run " +
                                   path(s.work / "truth-campaign-rolling") + common());
    ASSERT_EQ(r.code, 0) << r.output;
    records += "  - name: " + s.name + "\n    scene: " + s.scene + "\n    measured: " + path(csv) + "\n    runs: [";
    for (int k = 1; k <= kReplicates; ++k) records += (k > 1 ? ", " : "") + path(s.work / ("base-" + std::to_string(k)));
    records += "]\n";
  }

  const fs::path alone = kWork / "diagnose" / "campaign_physical_alone";
  const app_test::Result a = run("diagnose --measured " + path(kWork / "measured" / "campaign_physical.csv") + " --runs" +
                                 baseline_runs() + " --scene " + kScene + " --candidates " + candidates + " --out " +
                                 path(alone) + " --runs-dir " + path(kWork / "runs") + common());
  ASSERT_EQ(a.code, 0) << a.output;
  std::printf("one record: %s", a.output.c_str());
  EXPECT_FALSE(contains(named_effects(read_diagnosis(alone)), "rolling_resistance")) << "hidden: " << rolling;

  const fs::path campaign = kWork / "campaign_physical.yaml";
  std::ofstream(campaign) << "records:\n" << records;
  const fs::path out = kWork / "diagnose" / "campaign_physical";
  const app_test::Result c = run("diagnose-campaign " + path(campaign) + " --candidates " + candidates + " --out " +
                                 path(out) + " --runs-dir " + path(kWork / "campaign-runs") + common());
  ASSERT_EQ(c.code, 0) << c.output;
  std::printf("campaign: %s", c.output.c_str());
  const nlohmann::json d = read_json(out / "campaign.json");
  ASSERT_TRUE(d.is_object() && d["named"].is_object()) << "hidden: rolling_resistance " << rolling;
  EXPECT_EQ(d["named"]["effect"].get<std::string>(), "rolling_resistance");
  EXPECT_NEAR(d["named"]["value"].get<double>(), rolling, 3.0 * d["named"]["sigma"].get<double>());
  for (const nlohmann::json& confirmation : d["confirmations"]) {
    EXPECT_TRUE(confirmation["confirmed"].get<bool>()) << confirmation["record"].get<std::string>();
    for (const nlohmann::json& cell : confirmation["cells"])
      EXPECT_FALSE(cell["worse"].get<bool>()) << confirmation["record"].get<std::string>() << ": the "
                                              << cell["phase"].get<std::string>() << " "
                                              << cell["component"].get<std::string>() << " error is worse";
  }
}

}  // namespace
