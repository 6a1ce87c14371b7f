// A physical response learnt on a few piles, each pile responding in its own way: the mean
// response and the spread of the fits made with each pile's alone (response_scatter.h).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/physical_response.h"
#include "analysis/response_scatter.h"
#include "analysis/seeded_random.h"

namespace analysis {
namespace {

constexpr std::size_t kSamples = 300;
constexpr double kBaseline_deg = 35.0;

// the force a friction change of (theta - 35 deg) makes on a pile whose response is
// (1 + strength) times the typical one: a push of 2 N/deg, linear in theta
Record delta(double theta, double strength) {
  Record r;
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    r.time_s.push_back(t);
    r.force_N[0].push_back(-2.0 * (1.0 + strength) * (theta - kBaseline_deg) * t);
    r.force_N[1].push_back(0.8 * (1.0 + strength) * (theta - kBaseline_deg) * t);
  }
  return r;
}

PhysicalResponse probed(double strength) {
  PhysicalResponse r;
  r.effect = "interface_friction";
  r.baseline = kBaseline_deg;
  for (double theta : {25.0, 35.0, 45.0}) r.add(theta, delta(theta, strength));
  return r;
}

TEST(MeanResponse, AveragesThePilesDeltasAtEachValue) {
  const std::vector<PhysicalResponse> piles{probed(-0.4), probed(0.1), probed(0.6)};
  const PhysicalResponse mean = mean_response(piles);
  ASSERT_EQ(mean.values, piles.front().values);
  const Record at = mean.delta_at(25.0), expected = delta(25.0, 0.1);
  for (std::size_t i = 0; i < kSamples; ++i) EXPECT_NEAR(at.force_N[0][i], expected.force_N[0][i], 1e-12);
  PhysicalResponse other = probed(0.0);
  other.add(30.0, delta(30.0, 0.0));
  const std::vector<PhysicalResponse> mismatched{probed(0.0), other};
  EXPECT_THROW(mean_response(mismatched), std::invalid_argument);
}

// Each trial: three probe piles and a measured pile, their response strengths ~ N(0, 0.4),
// the measurement a friction of 22 deg plus 0.5 N of noise. The fit's own sigma sees the
// noise only; with the response scatter the sigma covers the hidden value as a sigma should.
TEST(ResponseScatter, TheSigmaCoversHowFarTheMeasuredPilesResponseStrays) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> unit(0.0, 1.0);
  constexpr int kTrials = 40;
  constexpr double kHidden_deg = 22.0;
  int covered_plain = 0, covered = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    PileResponses piles;
    for (int k = 0; k < 3; ++k) piles["interface_friction"].push_back(probed(0.4 * unit(rng)));
    const PhysicalResponse mean = mean_response(piles["interface_friction"]);
    Record measured = delta(kHidden_deg, 0.4 * unit(rng)), centre = delta(kBaseline_deg, 0.0);
    for (std::vector<double>& f : measured.force_N)
      for (double& v : f) v += 0.5 * unit(rng);
    ModelContext context{&measured, &centre, {{"interface_friction", &mean}}, 0.05, 41};
    ModelFit fit = fit_effect_model(context, {"interface_friction"});
    const ParameterEstimate plain = fit.parameters.front();
    add_response_scatter(fit, context, {"interface_friction"}, piles);
    const ParameterEstimate& widened = fit.parameters.front();
    EXPECT_DOUBLE_EQ(widened.value, plain.value);
    EXPECT_GT(widened.sigma, plain.sigma);
    covered_plain += std::abs(plain.value - kHidden_deg) < 2.0 * plain.sigma;
    covered += std::abs(widened.value - kHidden_deg) < 2.0 * widened.sigma;
  }
  EXPECT_GE(covered, 34) << "of 40 within 2 sigma (95 % expected)";
  EXPECT_LT(covered_plain, 20) << "the fit's own sigma sees only the noise";
}

// particle_size's probes make other grains: a pile's response is a probe run against the runs'
// mean, the systematic response (-300 N per unit of size in the horizontal force, growing
// through the dig) plus that probe pile's own chaos, 60 N of AR(1) over 1 s at each probe value
// (a pile that holds more gravel stays above the others). Five piles; the measurement a size of
// 0.6 plus 0.5 N of noise. The jackknife's standard error of the mean response lets the sigma
// cover the hidden value as a sigma should; the fit's own covers it in 72 % of the trials.
TEST(ResponseScatter, OtherGrainsTheSigmaCoversTheMeanResponsesOwnError) {
  SeededRandom random(31);
  auto systematic = [](double size, std::size_t i) { return -300.0 * (size - 1.0) * 0.01 * static_cast<double>(i); };
  auto probed_on_other_grains = [&] {
    PhysicalResponse r;
    r.effect = "particle_size";
    r.baseline = 1.0;
    const double phi = std::exp(-0.01 / 1.0);
    for (double size : {0.7, 1.0, 1.3}) {
      Record d;
      double chaos = 60.0 * random.normal();
      for (std::size_t i = 0; i < kSamples; ++i) {
        chaos = phi * chaos + std::sqrt(1.0 - phi * phi) * 60.0 * random.normal();
        d.time_s.push_back(0.01 * static_cast<double>(i));
        d.force_N[0].push_back(size == 1.0 ? 0.0 : systematic(size, i) + chaos);
        d.force_N[1].push_back(0.0);
      }
      r.add(size, std::move(d));
    }
    return r;
  };
  constexpr int kTrials = 200;  // binomial std of a 95 % share: 1.5 %
  constexpr double kHidden = 0.6;
  int covered_plain = 0, covered = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    PileResponses piles;
    for (int k = 0; k < 5; ++k) piles["particle_size"].push_back(probed_on_other_grains());
    const PhysicalResponse mean = mean_response(piles["particle_size"]);
    Record measured, centre;
    for (std::size_t i = 0; i < kSamples; ++i) {
      for (Record* r : {&measured, &centre}) r->time_s.push_back(0.01 * static_cast<double>(i));
      centre.force_N[0].push_back(0.0);
      centre.force_N[1].push_back(0.0);
      measured.force_N[0].push_back(systematic(kHidden, i) + 0.5 * random.normal());
      measured.force_N[1].push_back(0.5 * random.normal());
    }
    ModelContext context{&measured, &centre, {{"particle_size", &mean}}, 0.05, 41};
    ModelFit fit = fit_effect_model(context, {"particle_size"});
    const ParameterEstimate plain = fit.parameters.front();
    add_response_scatter(fit, context, {"particle_size"}, piles);
    const ParameterEstimate& widened = fit.parameters.front();
    EXPECT_DOUBLE_EQ(widened.value, plain.value);
    covered_plain += std::abs(plain.value - kHidden) < 2.0 * plain.sigma;
    covered += std::abs(widened.value - kHidden) < 2.0 * widened.sigma;
  }
  // 191 measured; one more pile's band (the paired rule) would cover nearly all, too wide
  EXPECT_GE(covered, 180) << "of 200 within 2 sigma (95 % expected)";
  EXPECT_LE(covered, 197) << "of 200 within 2 sigma (95 % expected)";
  EXPECT_LT(covered_plain, 170) << "the fit's own sigma sees the response's chaos in part only";
}

// A weak response among chaotic probe runs: the friction's systematic push (delta above) plus,
// on each of three probe piles and at each probe value, 60 N of AR(1) chaos that the common pile
// does not cancel; the measurement a friction of 28 deg plus 40 N of its own chaos. The mean
// response then carries 60/sqrt(3) N of chaos at 25 and 45 deg and none at 35, and a fit that
// takes it for the response is drawn back towards 35 deg, where a miss costs no chaos (measured:
// a mean fit of 30.5 deg over 100 trials). With the chaos's expected share taken out of the
// score (effect_model_fit.h) the fits centre on the hidden value (27.9 +- 0.4 deg).
TEST(MeanResponse, ItsChaosDoesNotDrawTheFitBackToTheModelsValue) {
  SeededRandom random(47);
  const double phi = std::exp(-0.01 / 0.3);
  auto ar1 = [&](double sd) {
    std::vector<double> out;
    double x = sd * random.normal();
    for (std::size_t i = 0; i < kSamples; ++i) {
      x = phi * x + std::sqrt(1.0 - phi * phi) * sd * random.normal();
      out.push_back(x);
    }
    return out;
  };
  auto chaotic_pile = [&] {
    PhysicalResponse r = probed(0.0);
    for (std::size_t k = 0; k < r.values.size(); ++k) {
      if (r.values[k] == kBaseline_deg) continue;
      const std::vector<double> chaos = ar1(60.0);
      for (std::size_t i = 0; i < kSamples; ++i) r.deltas[k].force_N[0][i] += chaos[i];
    }
    return r;
  };
  constexpr int kTrials = 100;
  constexpr double kHidden_deg = 28.0;
  double sum = 0.0, sum_plain = 0.0, squares = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const std::vector<PhysicalResponse> piles{chaotic_pile(), chaotic_pile(), chaotic_pile()};
    const PhysicalResponse mean = mean_response(piles);
    PhysicalResponse plain = mean;
    plain.noise_variances.clear();
    Record measured = delta(kHidden_deg, 0.0), centre = delta(kBaseline_deg, 0.0);
    const std::vector<double> chaos = ar1(40.0);
    for (std::size_t i = 0; i < kSamples; ++i) measured.force_N[0][i] += chaos[i];
    const ModelContext context{&measured, &centre, {{"interface_friction", &mean}}, 0.05, 41};
    const ModelContext plain_context{&measured, &centre, {{"interface_friction", &plain}}, 0.05, 41};
    const double fitted = fit_effect_model(context, {"interface_friction"}).parameters.front().value;
    sum += fitted;
    squares += fitted * fitted;
    sum_plain += fit_effect_model(plain_context, {"interface_friction"}).parameters.front().value;
  }
  const double mean_fit = sum / kTrials;
  const double standard_error = std::sqrt((squares / kTrials - mean_fit * mean_fit) / (kTrials - 1));
  EXPECT_NEAR(mean_fit, kHidden_deg, 3.0 * standard_error) << "standard error " << standard_error;
  EXPECT_GT(sum_plain / kTrials, kHidden_deg + 2.0) << "the chaos left in draws the fit back";
}

TEST(ResponseScatter, PilesThatRespondAlikeAddNothingAndOnePileIsLeftAlone) {
  Record measured = delta(28.0, 0.0), centre = delta(kBaseline_deg, 0.0);
  PileResponses same;
  same["interface_friction"] = {probed(0.2), probed(0.2), probed(0.2)};
  const PhysicalResponse mean = mean_response(same["interface_friction"]);
  const ModelContext context{&measured, &centre, {{"interface_friction", &mean}}, 0.05, 41};
  const auto scatter = response_scatter(context, {"interface_friction"}, same);
  ASSERT_EQ(scatter.size(), 1u);
  EXPECT_NEAR(scatter.front().second, 0.0, 1e-6);
  PileResponses one;
  one["interface_friction"] = {probed(0.2)};
  EXPECT_TRUE(response_scatter(context, {"interface_friction"}, one).empty());
}

}  // namespace
}  // namespace analysis
