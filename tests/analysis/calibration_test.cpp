// Calibration must find physical parameters hidden in synthetic measured data.
// The simulator is the analytic surrogate of surrogate_dig.h (the oracle, not
// DEM): the "measurement" is a surrogate run at hidden values from an independent
// pile seed (its own chaos, ~4 N horizontal, 2.5 N vertical, correlated over
// 0.15 s) plus 0.5 N of sensor noise, written and read back through the measured
// format; the calibration's runs use another seed, as a scene's runs would.
//
// Tolerances: a fitted value must lie within 4 of its own stated sigma of the
// hidden one (the sigma includes the n/n_eff inflation for correlated residuals;
// 4 sigma fails by chance with probability 6e-5) and the sigma must be
// informative (below a bound per parameter: a few % of its catalogue range).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "analysis/calibration.h"
#include "analysis/calibration_report.h"
#include "analysis/measured_csv.h"
#include "analysis/measured_data.h"
#include "analysis/synthesis.h"
#include "surrogate_dig.h"

namespace analysis {
namespace {

using testing::SurrogateParameters;

constexpr std::uint64_t kTruthSeed = 4242;  // the "real" pile
constexpr std::uint64_t kRunSeed = 1;       // the scene's pile

// A measured record of the surrogate dig at hidden parameters (base: a scene's own
// overrides, e.g. another bin width), through CSV + metadata and validation.
MeasuredData measured_at(const std::vector<std::string>& overrides, std::uint64_t noise_seed = 99) {
  const SimulationRun truth =
      testing::surrogate_simulation_run(testing::parameters_from_overrides(overrides), kTruthSeed, overrides);
  SynthesisOptions so;
  so.noise_sigma_N = {0.5, 0.5, 0.5};
  so.seed = noise_seed;
  const SyntheticMeasurement m = synthesize(truth, so);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bucketdem-cal-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_measured_csv(dir / "m.csv", m.record);
  write_measured_metadata(dir / "m.meta.yaml", m.metadata);
  MeasuredData data = load_measured(dir / "m.csv");
  std::filesystem::remove_all(dir);
  return data;
}

// The surrogate as a scene: its base overrides plus the trial's; counts its calls.
struct CountingSurrogate {
  std::vector<std::string> base;
  std::map<std::vector<std::string>, int> calls;
  Simulator simulator() {
    return [this](const std::vector<std::string>& overrides) {
      ++calls[overrides];
      std::vector<std::string> all = base;
      all.insert(all.end(), overrides.begin(), overrides.end());
      return testing::surrogate_run(testing::parameters_from_overrides(all), kRunSeed);
    };
  }
  int total() const {
    int n = 0;
    for (const auto& [key, count] : calls) n += count;
    return n;
  }
};

std::string friction(double deg) { return "contact.particle_bucket.friction_deg=" + std::to_string(deg); }
std::string size_scale(double s) { return "soil.size_scale=" + std::to_string(s); }

// BUCKETDEM_DEBUG_CALIBRATION=1: each fit's summary and report on stderr
void debug(const Calibration& c) {
  if (!std::getenv("BUCKETDEM_DEBUG_CALIBRATION")) return;
  const CalibrationReportInput in{{}, {}, &c, {}};
  std::fprintf(stderr, "%s\n%s\n", calibration_summary(c).c_str(), calibration_markdown(in).c_str());
}

void expect_found(const FittedParameter& f, double hidden, double max_sigma) {
  ASSERT_TRUE(std::isfinite(f.sigma)) << f.name;
  EXPECT_GT(f.sigma, 0.0) << f.name;
  EXPECT_LT(f.sigma, max_sigma) << f.name << ": an uninformative sigma";
  EXPECT_LT(std::abs(f.value - hidden), 4.0 * f.sigma) << f.name << " = " << f.value << " +- " << f.sigma
                                                       << ", hidden " << hidden;
  EXPECT_FALSE(f.at_lower || f.at_upper) << f.name;
}

TEST(Calibration, FindsAHiddenInterfaceFriction) {
  SeededRandom draw(77);
  for (int trial = 0; trial < 2; ++trial) {
    const double hidden = 35.0 + draw.sign() * draw.uniform(4.0, 9.0);  // deg, away from the start
    const MeasuredData m = measured_at({friction(hidden)});
    CountingSurrogate scene;
    CalibrationProblem problem;
    problem.simulators = {scene.simulator()};
    problem.records = {{"m.csv", &m, 0}};
    problem.parameters = {parse_calibration_parameter("interface_friction")};
    CalibrationOptions options;
    options.max_runs = 20;
    const Calibration c = calibrate(problem, options);
    SCOPED_TRACE(calibration_summary(c));
    debug(c);
    ASSERT_EQ(c.parameters.size(), 1u);
    expect_found(c.parameters[0], hidden, 1.5);  // deg, of a 45 deg range
    EXPECT_LT(c.objective, 0.5 * c.objective_start);
    EXPECT_LT(c.records[0].rmse_fit_fx_N, c.records[0].rmse_start_fx_N);
    EXPECT_GT(c.records[0].effective_samples, 2.0);
    EXPECT_LT(c.records[0].effective_samples, static_cast<double>(2 * c.records[0].samples))
        << "correlated residuals: fewer effective samples than samples";
    EXPECT_EQ(c.trials.back().purpose, "uncertainty");
    ASSERT_EQ(c.fitted_overrides.size(), 1u);
    ASSERT_EQ(c.fitted_overrides[0].size(), 1u);
    EXPECT_EQ(c.fitted_overrides[0][0].rfind("contact.particle_bucket.friction_deg=", 0), 0u);
  }
}

TEST(Calibration, FitsTwoRecordsOfTwoScenesTogether) {
  // two digs of the same gravel in bins of different width: each scene has its own
  // simulator; friction and particle size are fitted to both records at once
  const double hidden_friction = 29.0, hidden_size = 1.25;
  const std::vector<std::string> narrow = {"bin.width_m=0.6"}, wide = {"bin.width_m=0.9"};
  auto with = [](std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
  };
  const MeasuredData a = measured_at(with(narrow, {friction(hidden_friction), size_scale(hidden_size)}));
  const MeasuredData b = measured_at(with(wide, {friction(hidden_friction), size_scale(hidden_size)}), 7);
  CountingSurrogate scene_a{narrow, {}}, scene_b{wide, {}};
  CalibrationProblem problem;
  problem.simulators = {scene_a.simulator(), scene_b.simulator()};
  problem.records = {{"a.csv", &a, 0}, {"b.csv", &b, 1}};
  problem.parameters = {parse_calibration_parameter("interface_friction"),
                        parse_calibration_parameter("particle_size")};
  CalibrationOptions options;
  options.max_runs = 40;
  const Calibration c = calibrate(problem, options);
  SCOPED_TRACE(calibration_summary(c));
  debug(c);
  ASSERT_EQ(c.parameters.size(), 2u);
  expect_found(c.parameters[0], hidden_friction, 1.5);  // deg
  expect_found(c.parameters[1], hidden_size, 0.05);     // factor, of a 1.2 range
  ASSERT_EQ(c.records.size(), 2u);
  for (const RecordFit& r : c.records) EXPECT_LT(r.rmse_fit_fx_N, r.rmse_start_fx_N) << r.name;
  EXPECT_LT(c.records[0].rmse_fit_fz_N, c.records[0].rmse_start_fz_N) << "particle size acts on fz";
  ASSERT_EQ(c.correlation.size(), 2u);
  EXPECT_NEAR(c.correlation[0][0], 1.0, 1e-9);
  EXPECT_LE(std::abs(c.correlation[0][1]), 1.0 + 1e-9);
  // each trial simulates both scenes once: two runs per distinct parameter set
  EXPECT_EQ(scene_a.total() + scene_b.total(), c.runs);
  EXPECT_EQ(scene_a.total(), scene_b.total());
  EXPECT_LE(c.runs, options.max_runs);
}

TEST(Calibration, ARelativeEffectIsAFactorOnTheScenesOwnValue) {
  // a scene of grains 0.8x the shipped size (soil.size_scale 0.8); the real gravel is 1.3x that
  const std::vector<std::string> finer = {"soil.size_scale=0.8"};
  const MeasuredData m = measured_at({size_scale(1.04)});
  CountingSurrogate scene{finer, {}};
  CalibrationProblem problem;
  problem.simulators = {scene.simulator()};
  problem.scene_values = {{{"particle_size", 0.8}, {"interface_friction", 35.0}}};
  problem.records = {{"m.csv", &m, 0}};
  problem.parameters = {parse_calibration_parameter("particle_size")};
  CalibrationOptions options;
  options.max_runs = 20;
  const Calibration c = calibrate(problem, options);
  SCOPED_TRACE(calibration_summary(c));
  debug(c);
  EXPECT_EQ(c.parameters[0].start, 1.0) << "a relative effect starts at the scene's own value: factor 1";
  expect_found(c.parameters[0], 1.3, 0.05);  // factor, of a 1.2 range
  ASSERT_EQ(c.fitted_overrides.at(0).size(), 1u);
  const std::string& o = c.fitted_overrides[0][0];
  ASSERT_EQ(o.rfind("soil.size_scale=", 0), 0u) << o;
  EXPECT_NEAR(std::stod(o.substr(16)), 0.8 * c.parameters[0].value, 1e-6) << "factor x the scene's 0.8";
}

TEST(Calibration, AHiddenValueBeyondABoundGivesAFitAtTheBound) {
  const MeasuredData m = measured_at({friction(46.0)});
  CountingSurrogate scene;
  CalibrationProblem problem;
  problem.simulators = {scene.simulator()};
  problem.records = {{"m.csv", &m, 0}};
  problem.parameters = {parse_calibration_parameter("interface_friction=20:40")};
  CalibrationOptions options;
  options.max_runs = 20;
  const Calibration c = calibrate(problem, options);
  SCOPED_TRACE(calibration_summary(c));
  debug(c);
  for (const CalibrationTrial& t : c.trials) {
    EXPECT_GE(t.values[0], 20.0) << "never simulated outside the bounds";
    EXPECT_LE(t.values[0], 40.0);
  }
  EXPECT_NEAR(c.parameters[0].value, 40.0, 0.2);  // the bound's 1 % "at the bound" zone
  EXPECT_TRUE(c.parameters[0].at_upper);
  EXPECT_FALSE(c.parameters[0].at_lower);
  bool said = false;
  for (const std::string& n : c.notes) said |= n.find("upper bound") != std::string::npos;
  EXPECT_TRUE(said) << "the report must say that the fit sits at the bound";
  EXPECT_NE(calibration_summary(c).find("at the upper bound"), std::string::npos);
}

// Every run is announced before it is simulated: a trial's runs of its two scenes together,
// the uncertainty's finite differences (two parameters x two scenes) in one batch; the
// calibration is the same with the batches as without.
TEST(Calibration, EveryRunIsAnnouncedInABatchBeforeItIsSimulated) {
  const std::vector<std::string> narrow = {"bin.width_m=0.6"}, wide = {"bin.width_m=0.9"};
  const MeasuredData a = measured_at({narrow[0], friction(31.0), "contact.particle_particle.rolling_resistance=0.1"});
  const MeasuredData b = measured_at({wide[0], friction(31.0), "contact.particle_particle.rolling_resistance=0.1"}, 7);
  auto calibrated = [&](bool batched, std::size_t* largest, int* unannounced) {
    CountingSurrogate scene_a{narrow, {}}, scene_b{wide, {}};
    std::set<std::pair<std::size_t, std::vector<std::string>>> announced;
    CalibrationProblem problem;
    const Simulator sa = scene_a.simulator(), sb = scene_b.simulator();
    problem.simulators = {[&, sa](const std::vector<std::string>& o) {
                            *unannounced += announced.contains({0, o}) ? 0 : 1;
                            return sa(o);
                          },
                          [&, sb](const std::vector<std::string>& o) {
                            *unannounced += announced.contains({1, o}) ? 0 : 1;
                            return sb(o);
                          }};
    if (batched)
      problem.prepare_runs = [&](const std::vector<std::pair<std::size_t, std::vector<std::string>>>& batch) {
        *largest = std::max(*largest, batch.size());
        announced.insert(batch.begin(), batch.end());
      };
    problem.records = {{"a.csv", &a, 0}, {"b.csv", &b, 1}};
    problem.parameters = {parse_calibration_parameter("interface_friction"),
                          parse_calibration_parameter("rolling_resistance")};
    CalibrationOptions options;
    options.max_runs = 12;
    return calibrate(problem, options);
  };
  std::size_t largest = 0;
  int unannounced_plain = 0, unannounced = 0;
  const Calibration plain = calibrated(false, &largest, &unannounced_plain);
  const Calibration batched = calibrated(true, &largest, &unannounced);
  EXPECT_GT(unannounced_plain, 0) << "without batches no run is announced";
  EXPECT_EQ(unannounced, 0);
  EXPECT_EQ(largest, 4u) << "the uncertainty: two parameters on two scenes";
  ASSERT_EQ(plain.trials.size(), batched.trials.size());
  for (std::size_t k = 0; k < plain.trials.size(); ++k) {
    EXPECT_EQ(plain.trials[k].values, batched.trials[k].values);
    EXPECT_EQ(plain.trials[k].objective, batched.trials[k].objective);
  }
  EXPECT_EQ(plain.parameters[0].sigma, batched.parameters[0].sigma);
}

TEST(Calibration, RespectsTheRunBudgetAndNeverRepeatsARun) {
  const MeasuredData m1 = measured_at({friction(30.0), "contact.particle_particle.rolling_resistance=0.1"});
  const MeasuredData m2 = measured_at({friction(30.0), "contact.particle_particle.rolling_resistance=0.1"}, 5);
  for (int budget : {3, 6, 12}) {
    CountingSurrogate scene;
    CalibrationProblem problem;
    problem.simulators = {scene.simulator()};
    // two repeats of one dig: one scene, so one run per trial serves both records
    problem.records = {{"m1.csv", &m1, 0}, {"m2.csv", &m2, 0}};
    problem.parameters = {parse_calibration_parameter("interface_friction"),
                          parse_calibration_parameter("rolling_resistance")};
    CalibrationOptions options;
    options.max_runs = budget;
    const Calibration c = calibrate(problem, options);
    SCOPED_TRACE("budget " + std::to_string(budget) + ": " + calibration_summary(c));
    debug(c);
    EXPECT_LE(scene.total(), budget);
    EXPECT_EQ(scene.total(), c.runs);
    for (const auto& [overrides, count] : scene.calls) EXPECT_EQ(count, 1) << "simulated twice: " << overrides.front();
    int new_runs = 0;
    for (const CalibrationTrial& t : c.trials) new_runs += t.new_runs;
    EXPECT_EQ(new_runs, c.runs);
    // the search stops early and the two uncertainty runs are kept for the end
    EXPECT_EQ(c.trials.back().purpose, "uncertainty");
    EXPECT_TRUE(std::isfinite(c.parameters[0].sigma));
    if (budget < 12) {
      EXPECT_FALSE(c.converged);
    }
    EXPECT_LE(c.objective, c.objective_start);
  }
}

TEST(Calibration, ATrialAtValuesAlreadySimulatedCostsNoRun) {
  // the uncertainty probe of a fit at the start lands on BOBYQA's first step
  // (start + initial step = start + fd step when both are 10 % of the width)
  const MeasuredData m = measured_at({friction(35.0)});
  CountingSurrogate scene;
  CalibrationProblem problem;
  problem.simulators = {scene.simulator()};
  problem.records = {{"m.csv", &m, 0}};
  problem.parameters = {parse_calibration_parameter("interface_friction=20:50:35")};
  CalibrationOptions options;
  options.max_runs = 4;
  options.initial_step_fraction = options.fd_step_fraction;
  const Calibration c = calibrate(problem, options);
  SCOPED_TRACE(calibration_summary(c));
  debug(c);
  for (const auto& [overrides, count] : scene.calls) EXPECT_EQ(count, 1) << overrides.front();
  EXPECT_EQ(scene.total(), c.runs);
  EXPECT_EQ(c.runs, 3) << "the search's three runs; the probe was one of them";
  ASSERT_EQ(c.trials.back().purpose, "uncertainty");
  EXPECT_EQ(c.trials.back().new_runs, 0);
  EXPECT_TRUE(std::isfinite(c.parameters[0].sigma));
}

TEST(Calibration, ParameterSpecificationsAreChecked) {
  const CalibrationParameter d = parse_calibration_parameter("interface_friction");
  EXPECT_EQ(d.lower, 5.0);
  EXPECT_EQ(d.upper, 50.0);
  EXPECT_EQ(d.start, 35.0);
  const CalibrationParameter b = parse_calibration_parameter("rolling_resistance=0.05:0.2");
  EXPECT_EQ(b.lower, 0.05);
  EXPECT_EQ(b.upper, 0.2);
  EXPECT_DOUBLE_EQ(b.start, 0.125) << "the baseline 0 lies outside: mid-range";
  EXPECT_EQ(parse_calibration_parameter("density=2000:3000:2100").start, 2100.0);
  auto message = [](const char* spec) {
    try {
      parse_calibration_parameter(spec);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("interface_fricton").find("did you mean interface_friction"), std::string::npos);
  EXPECT_NE(message("sensor_gain").find("instrumental"), std::string::npos);
  EXPECT_NE(message("bucket_geometry").find("not a continuous"), std::string::npos);
  EXPECT_NE(message("interface_friction=1:40").find("catalogue range"), std::string::npos);
  EXPECT_NE(message("interface_friction=40:20").find("below the upper"), std::string::npos);
  EXPECT_NE(message("interface_friction=20").find("LO:HI"), std::string::npos);
  EXPECT_NE(message("interface_friction=20:x").find("not a number"), std::string::npos);
  EXPECT_NE(message("interface_friction=20:30:35").find("within the bounds"), std::string::npos);
}

TEST(Calibration, TheReportListsEveryTrialAndTheCalibratedSceneTheFit) {
  const MeasuredData m = measured_at({friction(30.0)});
  CountingSurrogate scene;
  CalibrationProblem problem;
  problem.simulators = {scene.simulator()};
  problem.records = {{"m.csv", &m, 0}};
  problem.parameters = {parse_calibration_parameter("interface_friction")};
  const Calibration c = calibrate(problem);  // the default budget
  EXPECT_LE(c.runs, 12);
  const CalibrationReportInput in{{"m.csv"}, {"scenes/small-dig.yaml"}, &c, {"scenes/small-dig.yaml"}};
  const std::string md = calibration_markdown(in);
  for (std::size_t k = 1; k <= c.trials.size(); ++k)
    EXPECT_NE(md.find("\n| " + std::to_string(k) + " "), std::string::npos) << "trial " << k;
  const std::string json = calibration_json(in).dump(2);
  EXPECT_NE(json.find("\"sigma\""), std::string::npos);
  EXPECT_NE(json.find("\"rmse_fit_N\""), std::string::npos);
  // the calibrated scene: the runs' own --set overrides and the fitted value (which wins)
  const std::string yaml = calibrated_scene_text("scenes/small-dig.yaml", "out/calibrated.yaml", c, 0,
                                                 {"dig.duration_s=2", "contact.particle_bucket.friction_deg=1"});
  EXPECT_EQ(yaml.rfind("# Written by bucketdem calibrate", 0), 0u);
  EXPECT_NE(yaml.find("extends: "), std::string::npos);
  EXPECT_NE(yaml.find("duration_s: 2"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("friction_deg: "), std::string::npos);
  EXPECT_EQ(yaml.find("friction_deg: 1\n"), std::string::npos) << yaml;
}

}  // namespace
}  // namespace analysis
