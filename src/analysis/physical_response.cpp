#include "analysis/physical_response.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/resampling.h"

namespace analysis {

Record on_grid(const Record& record, std::span<const double> grid_s) {
  Record out;
  out.time_s.assign(grid_s.begin(), grid_s.end());
  auto map = [&](const std::vector<double>& series) {
    std::vector<double> v;
    v.reserve(grid_s.size());
    for (double t : grid_s) v.push_back(interpolate_linear(record.time_s, series, t));
    return v;
  };
  for (Component c : record.components()) out.force(c) = map(record.force(c));
  if (record.has_trajectory()) {
    out.x_m = map(record.x_m);
    out.z_m = map(record.z_m);
    out.pitch_deg = map(record.pitch_deg);
  }
  return out;
}

Record force_difference(const Record& run, const Record& reference) {
  if (run.size() != reference.size()) throw std::invalid_argument("force difference: records on different grids");
  Record out;
  out.time_s = reference.time_s;
  for (Component c : reference.components())
    if (run.has(c)) {
      out.force(c).resize(run.size());
      for (std::size_t i = 0; i < run.size(); ++i) out.force(c)[i] = run.force(c)[i] - reference.force(c)[i];
    }
  return out;
}

void PhysicalResponse::add(double theta, Record delta) {
  if (!noise_variances.empty()) throw std::logic_error("a point added to a mean response: add it to its piles'");
  const auto it = std::lower_bound(values.begin(), values.end(), theta);
  const auto k = it - values.begin();
  if (it != values.end() && std::abs(*it - theta) < 1e-12) {
    deltas[static_cast<std::size_t>(k)] = std::move(delta);
    return;
  }
  values.insert(it, theta);
  deltas.insert(deltas.begin() + k, std::move(delta));
}

namespace {

// the quadratic through the three known values nearest theta (two if only two are known):
// their indices and Lagrange weights at theta
std::vector<std::pair<std::size_t, double>> interpolation_weights(const std::vector<double>& values, double theta) {
  std::vector<std::size_t> order(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(values[a] - theta) < std::abs(values[b] - theta); });
  order.resize(std::min<std::size_t>(3, order.size()));
  std::vector<std::pair<std::size_t, double>> out;
  for (std::size_t a : order) {
    double weight = 1.0;
    for (std::size_t b : order)
      if (a != b) weight *= (theta - values[b]) / (values[a] - values[b]);
    out.emplace_back(a, weight);
  }
  return out;
}

// sum over the interpolation's points of weight * series, per component
Record combine(const std::vector<Record>& series, const std::vector<std::pair<std::size_t, double>>& weights) {
  Record out;
  out.time_s = series.front().time_s;
  for (Component c : series.front().components()) {
    std::vector<double>& f = out.force(c);
    f.assign(out.time_s.size(), 0.0);
    for (const auto& [k, weight] : weights) {
      const std::vector<double>& d = series[k].force(c);
      for (std::size_t i = 0; i < f.size(); ++i) f[i] += weight * d[i];
    }
  }
  return out;
}

}  // namespace

Record PhysicalResponse::delta_at(double theta) const {
  if (values.empty()) throw std::logic_error("physical response without points");
  return combine(deltas, interpolation_weights(values, theta));
}

Record PhysicalResponse::noise_variance_at(double theta) const {
  if (noise_variances.empty()) return {};
  auto weights = interpolation_weights(values, std::clamp(theta, values.front(), values.back()));
  for (auto& [k, weight] : weights) weight *= weight;  // independent runs: variances add squared
  return combine(noise_variances, weights);
}

namespace {

// the piles' deltas averaged, value by value
PhysicalResponse mean_of_deltas(std::span<const PhysicalResponse> piles) {
  if (piles.empty()) throw std::invalid_argument("mean response of no piles");
  PhysicalResponse mean = piles.front();
  const double share = 1.0 / static_cast<double>(piles.size());
  for (Record& d : mean.deltas)
    for (std::vector<double>& f : d.force_N)
      for (double& v : f) v *= share;
  for (const PhysicalResponse& p : piles.subspan(1)) {
    if (p.values != mean.values) throw std::invalid_argument("mean response: piles probed at different values");
    for (std::size_t k = 0; k < p.deltas.size(); ++k)
      for (std::size_t c = 0; c < 3; ++c) {
        std::vector<double>& f = mean.deltas[k].force_N[c];
        const std::vector<double>& g = p.deltas[k].force_N[c];
        if (f.size() != g.size()) throw std::invalid_argument("mean response: piles on different grids");
        for (std::size_t i = 0; i < f.size(); ++i) f[i] += share * g[i];
      }
  }
  mean.noise_variances.clear();
  return mean;
}

// the variance of the mean's delta samples from the piles' chaos (N^2), per value: the piles'
// sample variance over their number
std::vector<Record> mean_noise_variances(std::span<const PhysicalResponse> piles, const PhysicalResponse& mean) {
  std::vector<Record> out = mean.deltas;
  const double k = static_cast<double>(piles.size());
  for (std::size_t value = 0; value < out.size(); ++value)
    for (std::size_t c = 0; c < 3; ++c) {
      std::vector<double>& v = out[value].force_N[c];
      const std::vector<double>& m = mean.deltas[value].force_N[c];
      std::fill(v.begin(), v.end(), 0.0);
      for (const PhysicalResponse& p : piles) {
        const std::vector<double>& g = p.deltas[value].force_N[c];
        for (std::size_t i = 0; i < v.size(); ++i) v[i] += (g[i] - m[i]) * (g[i] - m[i]) / ((k - 1.0) * k);
      }
    }
  return out;
}

}  // namespace

PhysicalResponse mean_response(std::span<const PhysicalResponse> piles) {
  PhysicalResponse mean = mean_of_deltas(piles);
  if (piles.size() >= 2) mean.noise_variances = mean_noise_variances(piles, mean);
  return mean;
}

std::optional<double> next_probe_outward(std::span<const double> known, double fitted, double min, double max) {
  if (known.size() < 2) return std::nullopt;
  const double lo = known[0], lo_step = known[1] - known[0];
  const double hi = known[known.size() - 1], hi_step = hi - known[known.size() - 2];
  if (fitted < lo + 0.5 * lo_step && lo > min) return std::max(min, lo - lo_step);
  if (fitted > hi - 0.5 * hi_step && hi < max) return std::min(max, hi + hi_step);
  return std::nullopt;
}

}  // namespace analysis
