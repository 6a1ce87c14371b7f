#include "analysis/effect_model_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <boost/math/tools/minima.hpp>

#include "analysis/effect_catalogue.h"
#include "analysis/resampling.h"

namespace analysis {

double ParameterEstimate::significance() const {
  if (!(sigma > 0.0)) return value == baseline ? 0.0 : std::numeric_limits<double>::infinity();
  return std::abs(value - baseline) / sigma;
}

double ModelFit::score_rms() const { return samples ? std::sqrt(rss / static_cast<double>(samples)) : 0.0; }

double ModelFit::rms_N() const { return samples ? std::sqrt(unweighted_rss / static_cast<double>(samples)) : 0.0; }

std::vector<std::size_t> scored_samples(const ModelContext& context) {
  const std::vector<double>& t = context.measured->time_s;
  const double step_s = median_time_step_s(*context.measured);
  const double margin = context.max_lag_s + step_s;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] - margin >= t.front() && t[i] + margin <= t.back()) out.push_back(i);
  return out;
}

namespace {

// the score less the responses' noise stays positive for its logarithm (the noise's estimate
// is itself a sample); held at the outermost probe's, the noise is a fraction of the RSS
constexpr double kLeastRssShare = 1e-3;

struct Evaluation {
  Record prediction;
  double rss = 0.0;
  double unweighted_rss = 0.0;
  double rho = 0.0;
  std::size_t samples = 0;
  InstrumentalFit instrumental;
};

struct Setup {
  const ModelContext& context;
  std::vector<std::size_t> samples;
  std::vector<Component> components;
  std::vector<std::string> physical;  // names
  bool offset = false, gain = false, lag = false;
  unsigned offset_components = 0b111;  // "sensor_offset.fz": that cell alone
};

// the component's sample weights, or nullptr for an unweighted fit
const std::vector<double>* sample_weights_of(const ModelContext& context, Component c) {
  const auto ci = static_cast<std::size_t>(c);
  return context.weights != nullptr && !(*context.weights)[ci].empty() ? &(*context.weights)[ci] : nullptr;
}

// The chaos the mean responses carry, as the score sees it: the sum over the scored samples of
// w gain^2 var(delta(theta)). A mean response learnt on K piles is the true response plus that
// chaos, so the RSS with it exceeds the true response's by this much in expectation, and by
// nothing at the model's value (var 0 there). Left in, it is a bowl around the model's value
// that draws every fit back to it and narrows its sigma: on the small dig a hidden rolling
// resistance of 0.2 was fitted 0.008 +- 0.014. Taken out, the score is unbiased for the true
// response's RSS.
double response_noise(const Setup& s, const std::vector<double>& thetas, double gain) {
  double noise = 0.0;
  for (std::size_t j = 0; j < s.physical.size(); ++j) {
    const Record v = s.context.responses.at(s.physical[j])->noise_variance_at(thetas[j]);
    for (Component c : s.components) {
      if (!v.has(c)) continue;
      const std::vector<double>* w = sample_weights_of(s.context, c);
      for (std::size_t i : s.samples) noise += (w != nullptr ? (*w)[i] : 1.0) * gain * gain * v.force(c)[i];
    }
  }
  return noise;
}

Evaluation evaluate(const Setup& s, const std::vector<double>& thetas) {
  Record reference = *s.context.centre;
  for (std::size_t j = 0; j < s.physical.size(); ++j) {
    const Record d = s.context.responses.at(s.physical[j])->delta_at(thetas[j]);
    for (Component c : s.components)
      if (d.has(c))
        for (std::size_t i = 0; i < reference.size(); ++i) reference.force(c)[i] += d.force(c)[i];
  }
  Evaluation e;
  e.prediction.time_s = reference.time_s;
  double gain = 1.0, lag_s = 0.0;
  PerComponent offset{};
  if (s.offset || s.gain || s.lag) {
    InstrumentalFitOptions o;
    o.fit_offset = s.offset;
    o.offset_components = s.offset_components;
    o.fit_gain = s.gain;
    o.fit_lag = s.lag;
    o.max_lag_s = s.context.max_lag_s;
    o.weights = s.context.weights;
    e.instrumental = fit_instrumental(reference, *s.context.measured, o);
    gain = e.instrumental.gain.value;
    lag_s = e.instrumental.lag_s.value;
    for (Component c : s.components) offset[static_cast<std::size_t>(c)] = e.instrumental.offset_N[static_cast<std::size_t>(c)].value;
  }
  double numerator = 0.0;
  for (Component c : s.components) {
    const auto ci = static_cast<std::size_t>(c);
    std::vector<double>& p = e.prediction.force(c);
    p.resize(reference.size());
    LinearCursor shifted(reference.time_s, reference.force(c));
    for (std::size_t i = 0; i < reference.size(); ++i)
      p[i] = gain * (lag_s == 0.0 ? reference.force(c)[i] : shifted.at(reference.time_s[i] - lag_s)) + offset[ci];
    const std::vector<double>* w = sample_weights_of(s.context, c);
    double previous = 0.0;
    bool first = true;
    for (std::size_t i : s.samples) {
      const double r = s.context.measured->force(c)[i] - p[i];
      const double weighted = w != nullptr ? std::sqrt((*w)[i]) * r : r;  // sqrt(w) r
      e.rss += weighted * weighted;
      e.unweighted_rss += r * r;
      if (!first) numerator += weighted * previous;
      previous = weighted;
      first = false;
    }
  }
  e.samples = s.samples.size() * s.components.size();
  e.rho = e.rss > 0.0 ? std::clamp(numerator / e.rss, 0.0, 0.999) : 0.0;
  e.rss = std::max(e.rss - response_noise(s, thetas, gain), kLeastRssShare * e.rss);
  return e;
}

// Weighted fits: each sigma from its white-noise value (the fit's, less the one inflation
// for all) times its own correlation inflation, the chaos seen through that parameter's
// sensitivity d prediction / d parameter (sample_weights.h).
void inflate_by_sensitivity(const Setup& s, const Evaluation& e, const std::vector<const EffectInfo*>& infos,
                            const std::vector<double>& thetas, double inflation, ModelFit& fit) {
  const ModelContext& context = s.context;
  const double instrumental_inflation =
      e.instrumental.effective_samples > 0.0
          ? static_cast<double>(e.instrumental.samples) / std::max(1.0, e.instrumental.effective_samples)
          : 1.0;
  const double gain = s.gain ? e.instrumental.gain.value : 1.0;
  const std::size_t size = fit.prediction.size();
  using Sensitivity = std::array<std::vector<double>, 3>;
  auto inflate = [&](ParameterEstimate& p, double white_sigma, const Sensitivity& j) {
    p.sigma = white_sigma * std::sqrt(correlation_inflation(*context.chaos, *context.weights, j, s.samples));
  };
  for (std::size_t j = 0; j < s.physical.size(); ++j) {
    const double h = 0.02 * (infos[j]->max - infos[j]->min);
    std::vector<double> lo = thetas, hi = thetas;
    lo[j] -= h, hi[j] += h;
    const Evaluation below = evaluate(s, lo), above = evaluate(s, hi);
    Sensitivity sensitivity;
    for (Component c : s.components) {
      const auto ci = static_cast<std::size_t>(c);
      sensitivity[ci].resize(size);
      for (std::size_t i = 0; i < size; ++i)
        sensitivity[ci][i] = (above.prediction.force(c)[i] - below.prediction.force(c)[i]) / (2.0 * h);
    }
    ParameterEstimate& p = fit.parameters[j];
    if (std::isfinite(p.sigma)) inflate(p, p.sigma / std::sqrt(inflation), sensitivity);
  }
  for (std::size_t k = s.physical.size(); k < fit.parameters.size(); ++k) {  // the instrumental ones
    ParameterEstimate& p = fit.parameters[k];
    if (!std::isfinite(p.sigma)) continue;
    Sensitivity sensitivity;
    for (Component c : s.components) {
      const auto ci = static_cast<std::size_t>(c);
      const std::vector<double>& pred = fit.prediction.force(c);
      std::vector<double>& out = sensitivity[ci];
      if (is_effect(p.name, Effect::sensor_gain)) {
        const double offset = s.offset ? e.instrumental.offset_N[ci].value : 0.0;
        out.resize(size);
        for (std::size_t i = 0; i < size; ++i) out[i] = gain != 0.0 ? (pred[i] - offset) / gain : 0.0;
      } else if (is_effect(p.name, Effect::time_lag)) {
        out.assign(size, 0.0);  // d prediction / d lag = - d prediction / dt
        for (std::size_t i = 1; i + 1 < size; ++i)
          out[i] = -(pred[i + 1] - pred[i - 1]) / (fit.prediction.time_s[i + 1] - fit.prediction.time_s[i - 1]);
      } else {
        out.assign(size, p.name == "sensor_offset." + std::string(component_column(c)) ? 1.0 : 0.0);
      }
    }
    inflate(p, p.sigma / std::sqrt(instrumental_inflation), sensitivity);
  }
}

}  // namespace

namespace {

Setup make_setup(const ModelContext& context, const std::vector<std::string>& effects) {
  Setup s{context, scored_samples(context), {}, {}};
  for (Component c : context.measured->components())
    if (context.centre->has(c)) s.components.push_back(c);
  for (const std::string& name : effects) {
    // one cell's offset: sensor_offset.fx, .fz or .fy
    if (name.rfind("sensor_offset.", 0) == 0) {
      bool known = false;
      for (Component c : s.components)
        if (name == "sensor_offset." + std::string(component_column(c))) {
          s.offset = known = true;
          s.offset_components = 1u << static_cast<unsigned>(c);
        }
      if (!known) throw std::invalid_argument(name + ": no such load-cell component in both records");
      continue;
    }
    const EffectInfo* e = find_effect(name);
    if (!e) throw std::invalid_argument(unknown_effect_message(name));
    if (e->kind == EffectKind::physical) {
      if (!context.responses.contains(name)) throw std::invalid_argument(name + ": no simulated response");
      s.physical.push_back(name);
    } else if (e->id == Effect::sensor_offset) {
      s.offset = true;
    } else if (e->id == Effect::sensor_gain) {
      s.gain = true;
    } else if (e->id == Effect::time_lag) {
      s.lag = true;
    } else {
      throw std::invalid_argument(name + " is not fitted as a model term (spikes are removed in preprocessing)");
    }
  }
  if (s.samples.size() < 20) throw std::invalid_argument("model fit: too few samples");
  return s;
}

// physical thetas: grid over the catalogue range, then Brent (Boost.Math) around the best
// grid point; two thetas by coordinate descent (three sweeps)
std::vector<double> best_thetas(const Setup& s, const std::vector<const EffectInfo*>& infos) {
  std::vector<double> thetas;
  for (const std::string& name : s.physical) thetas.push_back(s.context.responses.at(name)->baseline);
  for (int sweep = 0; sweep < (s.physical.size() > 1 ? 3 : 1); ++sweep)
    for (std::size_t j = 0; j < s.physical.size(); ++j) {
      auto rss_at = [&](double theta) {
        std::vector<double> t = thetas;
        t[j] = theta;
        return evaluate(s, t).rss;
      };
      const double lo = infos[j]->min, hi = infos[j]->max;
      const double step = (hi - lo) / (s.context.grid_points - 1);
      double best = thetas[j], best_rss = rss_at(best);
      for (int g = 0; g < s.context.grid_points; ++g) {
        const double theta = lo + g * step;
        const double r = rss_at(theta);
        if (r < best_rss) best = theta, best_rss = r;
      }
      std::uintmax_t iterations = 100;
      const double refined = boost::math::tools::brent_find_minima(rss_at, std::max(lo, best - step),
                                                                   std::min(hi, best + step),
                                                                   std::numeric_limits<double>::digits / 2, iterations)
                                 .first;
      thetas[j] = rss_at(refined) < best_rss ? refined : best;
    }
  return thetas;
}

// the fit at these physical thetas: its score, and each parameter's value and sigma (the
// physical ones' from the profiled RSS's curvature when `physical_sigmas`, otherwise 0: held)
ModelFit describe_fit(const Setup& s, const std::vector<const EffectInfo*>& infos, const std::vector<double>& thetas,
                      const std::vector<std::string>& effects, bool physical_sigmas) {
  const ModelContext& context = s.context;
  Evaluation e = evaluate(s, thetas);
  ModelFit fit;
  fit.effects = effects;
  fit.prediction = std::move(e.prediction);
  fit.samples = e.samples;
  fit.rss = e.rss;
  fit.unweighted_rss = e.unweighted_rss;
  fit.rho = e.rho;
  const auto n = static_cast<double>(fit.samples);
  fit.effective_samples = context.effective_fraction > 0.0 ? std::max(2.0, n * context.effective_fraction)
                                                           : std::max(2.0, n * (1.0 - fit.rho) / (1.0 + fit.rho));
  const double inflation = n / fit.effective_samples;
  fit.k = static_cast<int>(s.physical.size()) + (s.gain ? 1 : 0) + (s.lag ? 1 : 0) +
          (s.offset ? static_cast<int>(std::count_if(s.components.begin(), s.components.end(),
                                                     [&](Component c) {
                                                       return (s.offset_components >> static_cast<unsigned>(c)) & 1u;
                                                     }))
                    : 0);
  fit.bic = fit.effective_samples * std::log(std::max(fit.rss, 1e-300) / n) +
            fit.k * std::log(fit.effective_samples);
  const double sigma2 = fit.rss / std::max(1.0, n - fit.k);

  for (std::size_t j = 0; j < s.physical.size(); ++j) {
    const PhysicalResponse& response = *context.responses.at(s.physical[j]);
    ParameterEstimate p;
    p.name = s.physical[j];
    p.value = thetas[j];
    if (physical_sigmas) {
      // curvature of the profiled RSS, over 2 % of the range each side
      const double h = 0.02 * (infos[j]->max - infos[j]->min);
      auto rss_at = [&](double theta) {
        std::vector<double> t = thetas;
        t[j] = theta;
        return evaluate(s, t).rss;
      };
      const double curvature = (rss_at(thetas[j] - h) - 2.0 * fit.rss + rss_at(thetas[j] + h)) / (h * h);
      p.sigma = curvature > 0.0 ? std::sqrt(2.0 * sigma2 / curvature * inflation) : std::numeric_limits<double>::infinity();
    }
    p.baseline = response.baseline;
    p.unit = infos[j]->unit;
    p.extrapolated = thetas[j] < response.probe_min() - 1e-12 || thetas[j] > response.probe_max() + 1e-12;
    fit.parameters.push_back(p);
  }
  // the instrumental uncertainties are fit_instrumental's (at the fitted thetas)
  if (s.gain) fit.parameters.push_back({std::string(effect_name(Effect::sensor_gain)), e.instrumental.gain.value, e.instrumental.gain.sigma, 1.0, "", false});
  if (s.lag) fit.parameters.push_back({std::string(effect_name(Effect::time_lag)), e.instrumental.lag_s.value, e.instrumental.lag_s.sigma, 0.0, "s", false});
  if (s.offset)
    for (Component c : s.components) {
      const FittedValue& v = e.instrumental.offset_N[static_cast<std::size_t>(c)];
      if (!v.fitted) continue;
      fit.parameters.push_back({"sensor_offset." + std::string(component_column(c)), v.value, v.sigma, 0.0, "N", false});
    }
  if (context.chaos != nullptr && context.weights != nullptr) inflate_by_sensitivity(s, e, infos, thetas, inflation, fit);
  return fit;
}

std::vector<const EffectInfo*> physical_infos(const Setup& s) {
  std::vector<const EffectInfo*> infos;
  for (const std::string& name : s.physical) infos.push_back(find_effect(name));
  return infos;
}

}  // namespace

bool lag_at_its_bound(const ParameterEstimate& p, double max_lag_s) {
  return p.name == "time_lag" && std::abs(p.value) >= 0.97 * max_lag_s;
}

ModelFit fit_effect_model(const ModelContext& context, const std::vector<std::string>& effects) {
  const Setup s = make_setup(context, effects);
  const std::vector<const EffectInfo*> infos = physical_infos(s);
  return describe_fit(s, infos, best_thetas(s, infos), effects, true);
}

ModelFit fit_effect_model_at(const ModelContext& context, const std::vector<std::string>& effects,
                             const std::vector<double>& physical_values) {
  const Setup s = make_setup(context, effects);
  if (physical_values.size() != s.physical.size())
    throw std::invalid_argument("model fit: " + std::to_string(physical_values.size()) + " values for " +
                                std::to_string(s.physical.size()) + " physical effects");
  return describe_fit(s, physical_infos(s), physical_values, effects, false);
}

}  // namespace analysis
