#include "analysis/effect_profile.h"

#include <algorithm>
#include <cmath>

#include "analysis/effect_catalogue.h"

namespace analysis {

RecordModel::RecordModel(const AlignedComparison& aligned, Record centre, SampleWeights weights, ChaosProfile chaos,
                         std::map<std::string, PhysicalResponse> responses, const ModelContext& settings)
    : aligned_(aligned),
      centre_(std::move(centre)),
      weights_(std::move(weights)),
      chaos_(std::move(chaos)),
      responses_(std::move(responses)),
      context_(settings) {
  context_.measured = &aligned_.measured;
  context_.centre = &centre_;
  context_.responses.clear();
  for (const auto& [name, response] : responses_) context_.responses[name] = &response;
  if (context_.weights) context_.weights = &weights_;
  if (context_.chaos) context_.chaos = &chaos_;
}

ModelFit RecordModel::fit(const std::vector<std::string>& terms) const { return fit_effect_model(context_, terms); }

ModelFit RecordModel::fit_at(const std::string& effect, double value, const std::vector<std::string>& terms) const {
  std::vector<std::string> all{effect};
  all.insert(all.end(), terms.begin(), terms.end());
  return fit_effect_model_at(context_, all, {value});
}

double EffectProfile::chi2_at(double theta) const {
  return scale > 0.0 ? (fit_at(theta).rss - min_rss) * scale : 0.0;
}

ModelFit EffectProfile::fit_at(double theta) const { return model->fit_at(effect, theta, nuisance_terms); }

EffectProfile make_profile(std::shared_ptr<const RecordModel> model, const std::string& effect,
                           std::vector<std::string> nuisance_terms, const ParameterEstimate& alone) {
  EffectProfile p{effect, std::move(nuisance_terms), alone, 0.0, 0.0, std::move(model)};
  p.min_rss = p.fit_at(alone.value).rss;
  const EffectInfo* info = find_effect(effect);
  if (!info || !std::isfinite(alone.sigma) || !(alone.sigma > 0.0)) return p;
  // chi2 = 1 one sigma from the record's own value: the RSS's rise there, averaged over the
  // two sides (not the curvature at the value: a profile learnt from probe runs is a piecewise
  // quadratic, and a value on a kink has a curvature that says nothing of the rise a sigma
  // away). A side that leaves the catalogue's range is read at its edge, its rise taken as
  // quadratic out to the sigma.
  double rise = 0.0;
  int sides = 0;
  for (const double direction : {-1.0, 1.0}) {
    const double theta = std::clamp(alone.value + direction * alone.sigma, info->min, info->max);
    const double reach = std::abs(theta - alone.value);
    if (!(reach > 0.0)) continue;
    rise += (p.fit_at(theta).rss - p.min_rss) * std::pow(alone.sigma / reach, 2);
    ++sides;
  }
  if (sides > 0 && rise > 0.0) p.scale = sides / rise;
  return p;
}

}  // namespace analysis
