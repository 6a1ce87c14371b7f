#include "analysis/pile_scatter.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "analysis/comparison.h"
#include "analysis/effect_catalogue.h"
#include "analysis/prediction_band.h"

namespace analysis {

namespace {

// Each of `records` in turn plays the measurement against the mean of the others, fitted with
// `effects`: the squared distance of each parameter from its model value, summed by name
// (for the names that `keep` accepts), in the order first met
void leave_one_out(const std::vector<Record>& records, const ModelContext& context,
                   const std::vector<std::string>& effects, const std::function<bool(const std::string&)>& keep,
                   std::map<std::string, double>& squares, std::vector<std::string>& order) {
  for (std::size_t r = 0; r < records.size(); ++r) {
    std::vector<Record> others = records;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(r));
    const Record centre = band_from_replicates(others, BandKind::mean_std).centre_record();
    ModelContext pseudo = context;
    pseudo.measured = &records[r];
    pseudo.centre = &centre;
    pseudo.chaos = nullptr;  // only the values are used: skip the sigmas' inflation
    for (const ParameterEstimate& p : fit_effect_model(pseudo, effects).parameters) {
      if (!keep(p.name)) continue;
      if (!squares.contains(p.name)) order.push_back(p.name);
      squares[p.name] += (p.value - p.baseline) * (p.value - p.baseline);
    }
  }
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
  std::map<std::string, double> squares;
  std::vector<std::string> order;
  leave_one_out(a.replicates, context, effects, [](const std::string&) { return true; }, squares, order);
  // "one of n against n - 1" as one pile against the rest
  const double nd = static_cast<double>(n);
  std::map<std::string, double> pooled;  // per pile, summed over the piles counted
  std::map<std::string, double> piles;
  for (const auto& [name, sum] : squares) {
    pooled[name] = sum / (1.0 + 1.0 / (nd - 1.0));
    piles[name] = nd;
  }
  // A series' records are piles too, each with the effects of the rig: an instrumental effect
  // common to them cancels when one is fitted against the mean of the others, so their own
  // scatter counts with the replicates' (twice the piles for a series as long as the runs).
  // A physical effect moves the response the parameter is read through: its parameters keep
  // the replicates' scatter alone.
  const std::size_t k = a.measured_series.size();
  if (k >= 3) {
    std::map<std::string, double> record_squares;
    leave_one_out(a.measured_series, context, effects, instrumental_parameter, record_squares, order);
    const double kd = static_cast<double>(k);
    for (const auto& [name, sum] : record_squares) {
      pooled[name] += sum / (1.0 + 1.0 / (kd - 1.0));
      piles[name] += kd;
    }
  }
  const double scale = std::sqrt(new_draws_variance_factor(n, a.measured_records));
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& name : order)
    if (std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == name; }) == out.end())
      out.emplace_back(name, scale * std::sqrt(pooled[name] / piles[name]));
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
