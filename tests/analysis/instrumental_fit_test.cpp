// Fits of offset, gain and lag recover hidden values drawn from a seeded
// generator that the fit never sees, within their own stated uncertainty.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/instrumental_effects.h"
#include "analysis/instrumental_fit.h"
#include "analysis/seeded_random.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

struct Hidden {
  PerComponent offset_N{};
  double gain = 1.0;
  double lag_s = 0.0;
};

Hidden draw_hidden(SeededRandom& draw) {
  Hidden h;
  h.offset_N = {draw.uniform(-10.0, 10.0), draw.uniform(-10.0, 10.0), 0.0};
  h.gain = draw.uniform(0.8, 1.2);
  h.lag_s = draw.uniform(-0.2, 0.2);
  return h;
}

Record measure(const Record& truth, const Hidden& h, double noise_N, std::uint64_t seed) {
  Record r = instrumental::time_lag(truth, h.lag_s);
  r = instrumental::sensor_gain(r, h.gain);
  r = instrumental::sensor_offset(r, h.offset_N);
  return instrumental::sensor_noise(r, noise_N, seed);
}

const Record kReference = testing::SyntheticDig{}.make();

// |error| <= 4 sigma: with Gaussian errors and a calibrated sigma a single
// check fails with probability 6e-5; the sigma bounds make sure the check is
// not passed by an uninformative, huge uncertainty (2 N of noise on ~1700
// samples pins an offset to ~0.1 N, a gain to ~1e-3, a lag to a few ms).
TEST(InstrumentalFit, RecoversHiddenOffsetGainAndLag) {
  SeededRandom draw(77);
  for (int trial = 0; trial < 5; ++trial) {
    const Hidden hidden = draw_hidden(draw);
    const Record measured = measure(kReference, hidden, 2.0, 500 + static_cast<std::uint64_t>(trial));
    const InstrumentalFit fit = fit_instrumental(kReference, measured);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_NEAR(fit.gain.value, hidden.gain, 4.0 * fit.gain.sigma);
    EXPECT_NEAR(fit.lag_s.value, hidden.lag_s, 4.0 * fit.lag_s.sigma);
    for (std::size_t c = 0; c < 2; ++c)
      EXPECT_NEAR(fit.offset_N[c].value, hidden.offset_N[c], 4.0 * fit.offset_N[c].sigma);
    EXPECT_LT(fit.gain.sigma, 0.01);
    EXPECT_LT(fit.lag_s.sigma, 0.01);
    EXPECT_LT(fit.offset_N[0].sigma, 1.0);
    EXPECT_FALSE(fit.offset_N[2].fitted) << "no lateral series";
    EXPECT_NEAR(fit.rms_after_N, 2.0, 0.2) << "what is left is the noise";
    EXPECT_GT(fit.rms_before_N, fit.rms_after_N);
  }
}

// The stated sigma must mean what it says: over 40 hidden draws, about 95% of
// the errors should be within 2 sigma. Requiring >= 85% (34/40) leaves room for
// binomial scatter (expected 38, sd 1.4) but fails a sigma that is too small
// by a factor of ~1.5 (then only ~82% would fall within).
TEST(InstrumentalFit, StatedUncertaintyIsCalibrated) {
  SeededRandom draw(1234);
  int gain_ok = 0, lag_ok = 0, offset_ok = 0;
  const int trials = 40;
  for (int trial = 0; trial < trials; ++trial) {
    const Hidden hidden = draw_hidden(draw);
    const Record measured = measure(kReference, hidden, 2.0, 9000 + static_cast<std::uint64_t>(trial));
    const InstrumentalFit fit = fit_instrumental(kReference, measured, {true, true, true, 0.3, 0.0});
    gain_ok += std::abs(fit.gain.value - hidden.gain) <= 2.0 * fit.gain.sigma;
    lag_ok += std::abs(fit.lag_s.value - hidden.lag_s) <= 2.0 * fit.lag_s.sigma;
    offset_ok += std::abs(fit.offset_N[1].value - hidden.offset_N[1]) <= 2.0 * fit.offset_N[1].sigma;
  }
  EXPECT_GE(gain_ok, 34);
  EXPECT_GE(lag_ok, 34);
  EXPECT_GE(offset_ok, 34);
}

TEST(InstrumentalFit, SingleEffectFits) {
  const Record offset_only = instrumental::sensor_noise(instrumental::sensor_offset(kReference, {4.0, -6.0, 0.0}), 1.0, 3);
  const InstrumentalFit offset = fit_sensor_offset(kReference, offset_only);
  EXPECT_NEAR(offset.offset_N[0].value, 4.0, 4.0 * offset.offset_N[0].sigma);
  EXPECT_NEAR(offset.offset_N[1].value, -6.0, 4.0 * offset.offset_N[1].sigma);
  EXPECT_FALSE(offset.gain.fitted);

  const Record gain_only = instrumental::sensor_noise(instrumental::sensor_gain(kReference, 0.9), 1.0, 4);
  EXPECT_NEAR(fit_sensor_gain(kReference, gain_only).gain.value, 0.9, 4.0 * fit_sensor_gain(kReference, gain_only).gain.sigma);

  const Record lag_only = instrumental::sensor_noise(instrumental::time_lag(kReference, -0.12), 1.0, 5);
  const InstrumentalFit lag = fit_time_lag(kReference, lag_only);
  EXPECT_NEAR(lag.lag_s.value, -0.12, 4.0 * lag.lag_s.sigma);
  EXPECT_LT(lag.lag_s.sigma, 0.01);
}

// Correlated residuals (as DEM chaos gives) must widen the uncertainty, not
// leave the white-noise value: the effective sample count drops.
TEST(InstrumentalFit, CorrelatedResidualsInflateTheUncertainty) {
  Record smooth_noise = kReference;
  SeededRandom random(8);
  for (Component c : smooth_noise.components()) {
    double state = 0.0;
    for (double& f : smooth_noise.force(c)) {
      state = 0.9 * state + random.normal();  // AR(1), rho = 0.9
      f += state;
    }
  }
  const InstrumentalFit fit = fit_sensor_offset(kReference, smooth_noise);
  EXPECT_LT(fit.effective_samples, 0.1 * static_cast<double>(fit.samples));
}

// One mis-tared cell: an offset on fz alone is fitted as one parameter, the others left alone.
TEST(InstrumentalFit, AnOffsetOnOneCellAlone) {
  Hidden hidden;
  hidden.offset_N = {0.0, 7.5, 0.0};
  const Record measured = measure(kReference, hidden, 2.0, 901);
  InstrumentalFitOptions o;
  o.fit_gain = o.fit_lag = false;
  o.offset_components = 1u << static_cast<unsigned>(Component::vertical);
  const InstrumentalFit fit = fit_instrumental(kReference, measured, o);
  EXPECT_FALSE(fit.offset_N[static_cast<std::size_t>(Component::horizontal)].fitted);
  const FittedValue& fz = fit.offset_N[static_cast<std::size_t>(Component::vertical)];
  ASSERT_TRUE(fz.fitted);
  EXPECT_NEAR(fz.value, 7.5, 4.0 * fz.sigma);
  EXPECT_LT(fz.sigma, 0.5);
  o.offset_components = 0;
  EXPECT_THROW(fit_instrumental(kReference, measured, o), std::invalid_argument);
}

}  // namespace
}  // namespace analysis
