#include "analysis/pile_scatter.h"

#include <algorithm>
#include <cmath>

#include "analysis/comparison.h"
#include "analysis/effect_catalogue.h"
#include "analysis/prediction_band.h"

namespace analysis {

namespace {

// Each of `records` in turn plays the measurement against the mean of the others, fitted with
// `effects`: per parameter (in the fit's order), the squared distances from its model value,
// summed and scaled from "one of n against n - 1" to one pile against the rest
std::vector<std::pair<std::string, double>> leave_one_out(const std::vector<Record>& records,
                                                          const ModelContext& context,
                                                          const std::vector<std::string>& effects) {
  std::vector<std::pair<std::string, double>> squares;
  for (std::size_t r = 0; r < records.size(); ++r) {
    std::vector<Record> others = records;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(r));
    const Record centre = band_from_replicates(others, BandKind::mean_std).centre_record();
    ModelContext pseudo = context;
    pseudo.measured = &records[r];
    pseudo.centre = &centre;
    pseudo.chaos = nullptr;  // only the values are used: skip the sigmas' inflation
    const std::vector<ParameterEstimate> fitted = fit_effect_model(pseudo, effects).parameters;
    if (squares.empty())
      for (const ParameterEstimate& p : fitted) squares.emplace_back(p.name, 0.0);
    for (std::size_t j = 0; j < fitted.size(); ++j)
      squares[j].second += (fitted[j].value - fitted[j].baseline) * (fitted[j].value - fitted[j].baseline);
  }
  const double n = static_cast<double>(records.size());
  for (auto& entry : squares) entry.second /= 1.0 + 1.0 / (n - 1.0);
  return squares;
}

// a parameter of an instrumental effect ("sensor_offset.fz" of sensor_offset)
bool instrumental_parameter(const std::string& name) {
  const EffectInfo* info = find_effect(name.substr(0, name.find('.')));
  return info != nullptr && info->kind == EffectKind::instrumental;
}

}  // namespace

std::vector<std::pair<std::string, double>> pile_scatter(const AlignedComparison& a, const ModelContext& context,
                                                         const std::vector<std::string>& effects) {
  const std::size_t n = a.replicates.size();
  if (n < 3 || effects.empty()) return {};
  std::vector<std::pair<std::string, double>> out = leave_one_out(a.replicates, context, effects);
  // A series' records are piles too, each with the effects of the rig: an instrumental effect
  // common to them cancels when one is fitted against the mean of the others, so their own
  // scatter counts with the replicates', per pile. A physical effect moves the response the
  // parameter is read through: its parameters keep the replicates' scatter alone.
  const std::size_t k = a.measured_series.size();
  const std::vector<std::pair<std::string, double>> records =
      k >= 3 ? leave_one_out(a.measured_series, context, effects) : std::vector<std::pair<std::string, double>>{};
  const double scale = std::sqrt(new_draws_variance_factor(n, a.measured_records));
  for (std::size_t j = 0; j < out.size(); ++j) {
    double sum = out[j].second, piles = static_cast<double>(n);
    if (j < records.size() && instrumental_parameter(out[j].first)) {
      sum += records[j].second;
      piles += static_cast<double>(k);
    }
    out[j].second = scale * std::sqrt(sum / piles);
  }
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
