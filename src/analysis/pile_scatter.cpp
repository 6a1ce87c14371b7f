#include "analysis/pile_scatter.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace analysis {
namespace {

// the mean of the replicates but one, forces only, on their grid
Record mean_without(const std::vector<Record>& replicates, std::size_t left_out) {
  Record mean;
  mean.time_s = replicates.front().time_s;
  const double others = static_cast<double>(replicates.size() - 1);
  for (Component c : replicates.front().components()) {
    std::vector<double>& m = mean.force(c);
    m.assign(mean.time_s.size(), 0.0);
    for (std::size_t r = 0; r < replicates.size(); ++r) {
      if (r == left_out) continue;
      const std::vector<double>& f = replicates[r].force(c);
      for (std::size_t i = 0; i < m.size(); ++i) m[i] += f[i] / others;
    }
  }
  return mean;
}

}  // namespace

std::vector<std::pair<std::string, double>> pile_scatter(const AlignedComparison& a, const ModelContext& context,
                                                         const std::vector<std::string>& effects) {
  const std::size_t n = a.replicates.size();
  if (n < 3 || effects.empty()) return {};
  std::map<std::string, double> squares;
  std::vector<std::string> order;
  for (std::size_t r = 0; r < n; ++r) {
    const Record centre = mean_without(a.replicates, r);
    ModelContext pseudo = context;
    pseudo.measured = &a.replicates[r];
    pseudo.centre = &centre;
    for (const ParameterEstimate& p : fit_effect_model(pseudo, effects).parameters) {
      if (!squares.contains(p.name)) order.push_back(p.name);
      squares[p.name] += (p.value - p.baseline) * (p.value - p.baseline);
    }
  }
  const double nd = static_cast<double>(n);
  const double scale = std::sqrt((1.0 + 1.0 / nd) / (1.0 + 1.0 / (nd - 1.0)));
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
