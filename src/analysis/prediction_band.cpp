#include "analysis/prediction_band.h"

#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace analysis {

namespace {

// The two-sided t quantile: the value below which a fraction p of Student's t with dof degrees of
// freedom lies (dof need not be an integer: Welch's dof is not).
double t_quantile(double p, double dof) { return boost::math::quantile(boost::math::students_t(dof), p); }

}  // namespace

double gaussian_coverage(double k_sigmas) {
  if (!(k_sigmas > 0.0)) throw std::invalid_argument("band: the width in sigmas must be positive");
  return std::erf(k_sigmas / std::sqrt(2.0));
}

double new_draws_variance_factor(std::size_t replicates, std::size_t new_draws) {
  if (replicates == 0 || new_draws == 0)
    throw std::invalid_argument("band: needs at least one replicate and one new draw");
  return 1.0 / static_cast<double>(new_draws) + 1.0 / static_cast<double>(replicates);
}

double prediction_factor(std::size_t replicates, double coverage, std::size_t new_draws) {
  if (replicates < 2)
    throw std::invalid_argument("band: a prediction band needs at least two replicates, got " +
                                std::to_string(replicates));
  if (!(coverage > 0.0 && coverage < 1.0)) throw std::invalid_argument("band: coverage must lie in (0, 1)");
  return student_t_factor(replicates, coverage) * std::sqrt(new_draws_variance_factor(replicates, new_draws));
}

double student_t_factor(std::size_t values, double coverage) {
  if (values < 2) throw std::invalid_argument("band: a t factor needs at least two values, got " + std::to_string(values));
  if (!(coverage > 0.0 && coverage < 1.0)) throw std::invalid_argument("band: coverage must lie in (0, 1)");
  return t_quantile(0.5 * (1.0 + coverage), static_cast<double>(values) - 1.0);
}

SampleMoments sample_moments(std::span<const double> values) {
  SampleMoments out;
  if (values.empty()) return out;
  const auto n = static_cast<double>(values.size());
  for (double v : values) out.mean += v / n;
  if (values.size() < 2) return out;
  double ss = 0.0;
  for (double v : values) ss += (v - out.mean) * (v - out.mean);
  out.variance = ss / (n - 1.0);
  return out;
}

ReplicateSpread replicate_spread(const std::vector<double>& values, std::size_t new_draws) {
  const SampleMoments m = sample_moments(values);
  ReplicateSpread out;
  out.mean = m.mean;
  if (values.size() < 2) return out;
  out.next_sigma = std::sqrt(m.variance * new_draws_variance_factor(values.size(), new_draws));
  return out;
}

double mean_difference_half_width(std::span<const double> replicates, std::span<const double> new_values,
                                  std::size_t new_draws, double coverage) {
  if (replicates.size() < 2)
    throw std::invalid_argument("band: a difference of means needs at least two replicates, got " +
                                std::to_string(replicates.size()));
  if (!(coverage > 0.0 && coverage < 1.0)) throw std::invalid_argument("band: coverage must lie in (0, 1)");
  const SampleMoments r = sample_moments(replicates);
  const auto n = static_cast<double>(replicates.size());
  if (new_values.size() < 3)
    return prediction_factor(replicates.size(), coverage, new_draws) * std::sqrt(r.variance);
  const SampleMoments m = sample_moments(new_values);
  const auto k = static_cast<double>(new_values.size());
  const double a = r.variance / n, b = m.variance / k;
  if (a + b == 0.0) return 0.0;
  const double dof = (a + b) * (a + b) / (a * a / (n - 1.0) + b * b / (k - 1.0));
  return t_quantile(0.5 * (1.0 + coverage), dof) * std::sqrt(a + b);
}

}  // namespace analysis
