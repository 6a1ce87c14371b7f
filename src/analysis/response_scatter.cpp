#include "analysis/response_scatter.h"

#include <cmath>

#include "analysis/prediction_band.h"

namespace analysis {

std::vector<std::pair<std::string, double>> response_scatter(const ModelContext& context,
                                                             const std::vector<std::string>& effects,
                                                             const PileResponses& piles,
                                                             std::size_t measured_piles) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& effect : effects) {
    const auto it = piles.find(effect);
    if (it == piles.end() || it->second.size() < 2) continue;
    std::vector<double> values;
    for (const PhysicalResponse& one : it->second) {
      ModelContext single = context;
      single.responses[effect] = &one;
      single.chaos = nullptr;  // only the values are used
      for (const ParameterEstimate& p : fit_effect_model(single, effects).parameters)
        if (p.name == effect) values.push_back(p.value);
    }
    if (values.size() < 2) continue;
    const double k = static_cast<double>(values.size());
    double mean = 0.0, square = 0.0;
    for (double v : values) mean += v / k;
    for (double v : values) square += (v - mean) * (v - mean);
    // the half-width of the band that holds one more pile's value (the mean of the measured
    // piles') as often as +-2 sigma hold a Gaussian draw, over 2: a sigma whose 2-sigma
    // interval means what it says with K piles
    const double factor = 0.5 * prediction_factor(values.size(), gaussian_coverage(2.0), measured_piles);
    out.emplace_back(effect, factor * std::sqrt(square / (k - 1.0)));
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
