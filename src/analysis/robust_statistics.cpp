#include "analysis/robust_statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace analysis {

namespace {
// the MAD of a Gaussian is 0.6745 sigma
constexpr double kMadToSigma = 1.4826;
}  // namespace

double median(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("median of no values");
  std::vector<double> v(values.begin(), values.end());
  const std::size_t half = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half), v.end());
  const double upper = v[half];
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half));
  return 0.5 * (lower + upper);
}

double median_absolute_deviation(std::span<const double> values) {
  const double m = median(values);
  std::vector<double> deviation(values.size());
  std::transform(values.begin(), values.end(), deviation.begin(), [m](double x) { return std::abs(x - m); });
  return median(deviation);
}

double robust_sigma(std::span<const double> values) { return kMadToSigma * median_absolute_deviation(values); }

double noise_sigma_from_differences(std::span<const double> values) {
  if (values.size() < 3) throw std::invalid_argument("noise estimate needs at least three samples");
  std::vector<double> diff(values.size() - 1);
  for (std::size_t i = 1; i < values.size(); ++i) diff[i - 1] = values[i] - values[i - 1];
  return robust_sigma(diff) / std::sqrt(2.0);
}

double mean(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("mean of no values");
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double lag1_autocorrelation(std::span<const double> values) {
  if (values.size() < 3) return 0.0;
  const double m = mean(values);
  double numerator = 0.0;
  double denominator = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    denominator += (values[i] - m) * (values[i] - m);
    if (i > 0) numerator += (values[i] - m) * (values[i - 1] - m);
  }
  return denominator > 0.0 ? numerator / denominator : 0.0;
}

}  // namespace analysis
