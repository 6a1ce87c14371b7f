#include "analysis/pile_scatter.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/comparison.h"
#include "analysis/prediction_band.h"

namespace analysis {

std::vector<std::pair<std::string, double>> pile_scatter(const AlignedComparison& a, const ModelContext& context,
                                                         const std::vector<std::string>& effects) {
  const std::size_t n = a.replicates.size();
  if (n < 3 || effects.empty()) return {};
  std::map<std::string, double> squares;
  std::vector<std::string> order;
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<Record> others = a.replicates;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(r));
    const Record centre = band_from_replicates(others, BandKind::mean_std).centre_record();
    ModelContext pseudo = context;
    pseudo.measured = &a.replicates[r];
    pseudo.centre = &centre;
    pseudo.chaos = nullptr;  // only the values are used: skip the sigmas' inflation
    for (const ParameterEstimate& p : fit_effect_model(pseudo, effects).parameters) {
      if (!squares.contains(p.name)) order.push_back(p.name);
      squares[p.name] += (p.value - p.baseline) * (p.value - p.baseline);
    }
  }
  const double nd = static_cast<double>(n);
  const double scale = std::sqrt(new_draws_variance_factor(n, a.measured_records) / (1.0 + 1.0 / (nd - 1.0)));
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& name : order) out.emplace_back(name, scale * std::sqrt(squares[name] / nd));
  return out;
}

ModelFit fit_with_pile_scatter(const AlignedComparison& a, const ModelContext& context,
                               const std::vector<std::string>& effects) {
  ModelFit fit = fit_effect_model(context, effects);
  for (const auto& [name, scatter] : pile_scatter(a, context, effects))
    for (ParameterEstimate& p : fit.parameters)
      if (p.name == name) p.sigma = std::max(p.sigma, scatter);
  return fit;
}

}  // namespace analysis
