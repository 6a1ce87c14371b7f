#include "analysis/pile_scatter.h"

#include <algorithm>
#include <cmath>

#include "analysis/comparison.h"
#include "analysis/effect_catalogue.h"
#include "analysis/prediction_band.h"
#include "analysis/sample_weights.h"
#include "analysis/seeded_random.h"

namespace analysis {

namespace {

// The groups of `size` of the indices 0 .. n - 1 that play the measurement: every one when
// there are at most kMaxGroups, else kMaxGroups drawn with a fixed seed (the same every run)
constexpr std::size_t kMaxGroups = 64;

std::vector<std::vector<std::size_t>> measurement_groups(std::size_t n, std::size_t size) {
  double count = 1.0;  // n choose size
  for (std::size_t i = 0; i < size; ++i) count = count * static_cast<double>(n - i) / static_cast<double>(i + 1);
  std::vector<std::vector<std::size_t>> groups;
  if (count <= static_cast<double>(kMaxGroups)) {
    std::vector<std::size_t> g(size);
    for (std::size_t i = 0; i < size; ++i) g[i] = i;
    while (true) {  // lexicographic combinations
      groups.push_back(g);
      std::size_t i = size;
      while (i > 0 && g[i - 1] == n - size + i - 1) --i;
      if (i == 0) return groups;
      ++g[i - 1];
      for (std::size_t j = i; j < size; ++j) g[j] = g[j - 1] + 1;
    }
  }
  SeededRandom random(0x9e3779b97f4a7c15ULL ^ (n << 8) ^ size);
  for (std::size_t k = 0; k < kMaxGroups; ++k) {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    for (std::size_t i = 0; i < size; ++i) std::swap(order[i], order[i + random.index(n - i)]);
    std::vector<std::size_t> g(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(size));
    std::sort(g.begin(), g.end());
    groups.push_back(std::move(g));
  }
  return groups;
}

// A comparison of `measured` (the mean of `records` piles) against the replicates of `band`
// alone, with the measurement's noise: what sample_weights learns from
AlignedComparison held_out_comparison(const Record& measured, std::size_t records, ScatterBand band,
                                      const PerComponent& noise_sigma_N) {
  AlignedComparison out;
  out.measured = measured;
  out.measured_records = records;
  out.replicates = band.members;
  out.band = std::move(band);
  out.noise_sigma_N = noise_sigma_N;
  return out;
}

// The model fitted to the mean of records[group] against the mean of the others. With
// `reweigh` (the comparison the records are the replicates of) and weighted fits, the weights
// are learnt from the others alone: weights from every replicate trust the samples where the
// left-out piles happen to agree with the rest (test PileScatter.AWeightedLagOfOneMorePile...:
// a scatter 0.30 of one more pile's lag; the small dig's series: 0.021 s, against 0.030 s
// learnt without them).
std::vector<ParameterEstimate> fit_as_measurement(const std::vector<Record>& records,
                                                  const std::vector<std::size_t>& group, const ModelContext& context,
                                                  const std::vector<std::string>& effects,
                                                  const AlignedComparison* reweigh) {
  std::vector<Record> in, out;
  for (std::size_t r = 0; r < records.size(); ++r)
    (std::binary_search(group.begin(), group.end(), r) ? in : out).push_back(records[r]);
  const Record measured = in.size() == 1 ? in.front() : band_from_replicates(in, BandKind::mean_std).centre_record();
  ScatterBand others = band_from_replicates(out, BandKind::mean_std);
  const Record centre = others.centre_record();
  ModelContext pseudo = context;
  pseudo.measured = &measured;
  pseudo.centre = &centre;
  pseudo.chaos = nullptr;  // only the values are used: skip the sigmas' inflation
  SampleWeights weights;
  if (reweigh && context.weights) {
    weights = sample_weights(held_out_comparison(measured, in.size(), std::move(others), reweigh->noise_sigma_N));
    pseudo.weights = &weights;
  }
  return fit_effect_model(pseudo, effects).parameters;
}

// Each group of `size` of records[first ..] in turn plays the measurement against the mean of
// all the others (fit_as_measurement): per parameter (in the fit's order), the mean squared
// distance from its model value, scaled from "m against n - m" to the variance of one pile by
// 1 / (1/m + 1/(n - m)). A lag fitted at its bound does not count: it is no lag found (and
// never named), and one such pile of six put a single record's lag limit at 0.40 s, beyond
// the range. When every one is there, the variance is the whole range's.
std::vector<std::pair<std::string, double>> leave_group_out(const std::vector<Record>& records, std::size_t size,
                                                            const ModelContext& context,
                                                            const std::vector<std::string>& effects,
                                                            const AlignedComparison* reweigh, std::size_t first = 0) {
  std::vector<std::pair<std::string, double>> squares;
  std::vector<double> counted;  // per parameter: the groups whose value counts
  for (std::vector<std::size_t> group : measurement_groups(records.size() - first, size)) {
    for (std::size_t& r : group) r += first;
    const std::vector<ParameterEstimate> fitted = fit_as_measurement(records, group, context, effects, reweigh);
    if (squares.empty()) {
      for (const ParameterEstimate& p : fitted) squares.emplace_back(p.name, 0.0);
      counted.assign(fitted.size(), 0.0);
    }
    for (std::size_t j = 0; j < fitted.size(); ++j) {
      if (lag_at_its_bound(fitted[j], context.max_lag_s)) continue;
      squares[j].second += (fitted[j].value - fitted[j].baseline) * (fitted[j].value - fitted[j].baseline);
      counted[j] += 1.0;
    }
  }
  const double m = static_cast<double>(size), n = static_cast<double>(records.size());
  for (std::size_t j = 0; j < squares.size(); ++j)
    squares[j].second = counted[j] > 0.0 ? squares[j].second / (counted[j] * (1.0 / m + 1.0 / (n - m)))
                                         : context.max_lag_s * context.max_lag_s;
  return squares;
}

// a parameter of an instrumental effect ("sensor_offset.fz" of sensor_offset)
bool instrumental_parameter(const std::string& name) {
  const EffectInfo* info = find_effect(name.substr(0, name.find('.')));
  return info != nullptr && info->kind == EffectKind::instrumental;
}

// A physical parameter is read through a response learnt on the first `response_piles`
// replicates' piles, whose own chaos the response carries: played as the measurement, such a
// pile fits near the model's value. So the physical parameters' variances in `variances` are
// measured again on the piles that taught no response, when 3 or more did not.
void physical_on_fresh_piles(std::vector<std::pair<std::string, double>>& variances, const AlignedComparison& a,
                             const ModelContext& context, const std::vector<std::string>& effects,
                             std::size_t response_piles) {
  const std::size_t n = a.replicates.size();
  const std::size_t fresh = n > response_piles ? n - response_piles : 0;
  const auto physical = [](const auto& entry) { return !instrumental_parameter(entry.first); };
  if (response_piles == 0 || fresh < 3 || std::none_of(variances.begin(), variances.end(), physical)) return;
  const std::size_t group = std::clamp<std::size_t>(a.measured_records, 1, fresh / 2);
  const std::vector<std::pair<std::string, double>> on_fresh =
      leave_group_out(a.replicates, group, context, effects, &a, response_piles);
  for (std::size_t j = 0; j < variances.size(); ++j)
    if (physical(variances[j])) variances[j].second = on_fresh[j].second;
}

}  // namespace

std::vector<std::pair<std::string, double>> pile_scatter(const AlignedComparison& a, const ModelContext& context,
                                                         const std::vector<std::string>& effects,
                                                         std::size_t response_piles) {
  const std::size_t n = a.replicates.size();
  if (n < 3 || effects.empty()) return {};
  // The measurement is the mean of K records: the pseudo-measurements are means of as many
  // replicates as the rest can spare (K, at most half of them).
  const std::size_t group = std::clamp<std::size_t>(a.measured_records, 1, n / 2);
  std::vector<std::pair<std::string, double>> out = leave_group_out(a.replicates, group, context, effects, &a);
  physical_on_fresh_piles(out, a, context, effects, response_piles);
  // A series' records are piles too, each with the effects of the rig: an instrumental effect
  // common to them cancels when one half is fitted against the mean of the others, so their
  // own scatter counts with the replicates', per pile. A physical effect moves the response
  // the parameter is read through: its parameters keep the replicates' scatter alone.
  const std::size_t k = a.measured_series.size();
  const std::vector<std::pair<std::string, double>> records =
      k >= 3 ? leave_group_out(a.measured_series, k / 2, context, effects, nullptr)
             : std::vector<std::pair<std::string, double>>{};
  const double scale = std::sqrt(new_draws_variance_factor(n, a.measured_records));
  for (std::size_t j = 0; j < out.size(); ++j) {
    double sum = out[j].second * static_cast<double>(n), piles = static_cast<double>(n);
    if (j < records.size() && instrumental_parameter(out[j].first)) {
      sum += records[j].second * static_cast<double>(k);
      piles += static_cast<double>(k);
    }
    out[j].second = scale * std::sqrt(sum / piles);
  }
  return out;
}

ModelFit fit_with_pile_scatter(const AlignedComparison& a, const ModelContext& context,
                               const std::vector<std::string>& effects, std::size_t response_piles) {
  ModelFit fit = fit_effect_model(context, effects);
  for (const auto& [name, scatter] : pile_scatter(a, context, effects, response_piles))
    for (ParameterEstimate& p : fit.parameters)
      if (p.name == name) p.sigma = std::max(p.sigma, scatter);
  return fit;
}

}  // namespace analysis
