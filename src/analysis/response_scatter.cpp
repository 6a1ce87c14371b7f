#include "analysis/response_scatter.h"

#include <cmath>
#include <stdexcept>

#include "analysis/effect_catalogue.h"
#include "analysis/prediction_band.h"

namespace analysis {

namespace {

// the fitted value of `effect` with `response` in place of its mean response
double fitted_with(const ModelContext& context, const std::vector<std::string>& effects, const std::string& effect,
                   const PhysicalResponse& response) {
  ModelContext single = context;
  single.responses[effect] = &response;
  single.chaos = nullptr;  // only the values are used
  for (const ParameterEstimate& p : fit_effect_model(single, effects).parameters)
    if (p.name == effect) return p.value;
  throw std::invalid_argument("response scatter: " + effect + " is not among the fitted effects");
}

double sample_std(const std::vector<double>& values) { return std::sqrt(sample_moments(values).variance); }

}  // namespace

std::vector<std::pair<std::string, double>> response_scatter(const ModelContext& context,
                                                             const std::vector<std::string>& effects,
                                                             const PileResponses& piles,
                                                             std::size_t measured_piles) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& effect : effects) {
    const auto it = piles.find(effect);
    if (it == piles.end() || it->second.size() < 2) continue;
    const std::vector<PhysicalResponse>& responses = it->second;
    const std::size_t k = responses.size();
    const EffectInfo* info = find_effect(effect);
    if (info && info->other_grains) {
      // the mean response's own standard error, by the delete-one jackknife over the piles
      std::vector<double> left_out;
      for (std::size_t i = 0; i < k; ++i) {
        std::vector<PhysicalResponse> others;
        for (std::size_t j = 0; j < k; ++j)
          if (j != i) others.push_back(responses[j]);
        left_out.push_back(fitted_with(context, effects, effect, mean_response(others)));
      }
      const double kd = static_cast<double>(k);
      const double jackknife = sample_std(left_out) * (kd - 1.0) / std::sqrt(kd);
      out.emplace_back(effect, 0.5 * student_t_factor(k, gaussian_coverage(2.0)) * jackknife);
      continue;
    }
    std::vector<double> values;
    for (const PhysicalResponse& one : responses) values.push_back(fitted_with(context, effects, effect, one));
    // the half-width of the band that holds one more pile's value (the mean of the measured
    // piles') as often as +-2 sigma hold a Gaussian draw, over 2: a sigma whose 2-sigma
    // interval means what it says with K piles
    const double factor = 0.5 * prediction_factor(values.size(), gaussian_coverage(2.0), measured_piles);
    out.emplace_back(effect, factor * sample_std(values));
  }
  return out;
}

void add_response_scatter(ModelFit& fit, const ModelContext& context, const std::vector<std::string>& effects,
                          const PileResponses& piles, std::size_t measured_piles) {
  for (const auto& [name, scatter] : response_scatter(context, effects, piles, measured_piles))
    for (ParameterEstimate& p : fit.parameters)
      if (p.name == name) p.sigma = std::hypot(p.sigma, scatter);
}

}  // namespace analysis
