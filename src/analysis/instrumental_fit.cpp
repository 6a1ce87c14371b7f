#include "analysis/instrumental_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/resampling.h"

namespace analysis {

namespace {

struct Problem {
  const Record& reference;
  const Record& measured;
  std::vector<Component> components;
  std::vector<std::size_t> samples;  // measured indices used
  bool fit_gain = true;
  bool fit_offset = true;
  const SampleWeights* weights = nullptr;
  std::vector<Eigen::Index> offset_column;  // per component: its column, or -1 (no offset)
  double weight(Component c, std::size_t i) const {
    if (weights == nullptr) return 1.0;
    const std::vector<double>& w = (*weights)[static_cast<std::size_t>(c)];
    return w.empty() ? 1.0 : w[i];
  }
};

struct LinearSolution {
  Eigen::VectorXd parameters;  // [gain?, offsets...]
  Eigen::MatrixXd inverse_normal;  // (A^T A)^-1
  Eigen::VectorXd residuals;   // component-major: all samples of the first component, then the next
  Eigen::VectorXd weights;     // of those rows
  double rss = 0.0;            // sum of w r^2
  double unweighted_rss = 0.0;
};

// Least squares for gain and offsets with the reference shifted by lag_s.
// The design matrix is [shifted reference | one indicator column per
// component]; its normal equations are at most 4 x 4, so they are accumulated
// directly instead of forming the (samples x parameters) matrix at every lag.
LinearSolution solve_at_lag(const Problem& p, double lag_s) {
  const std::size_t n = p.samples.size();
  const std::size_t components = p.components.size();
  const Eigen::Index gain_columns = p.fit_gain ? 1 : 0;
  Eigen::Index columns = gain_columns;
  for (Eigen::Index c : p.offset_column) columns = std::max(columns, c + 1);
  Eigen::VectorXd shifted(static_cast<Eigen::Index>(n * components));
  Eigen::VectorXd y(static_cast<Eigen::Index>(n * components));
  Eigen::VectorXd w(static_cast<Eigen::Index>(n * components));
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(columns, columns);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(columns);
  for (std::size_t k = 0; k < components; ++k) {
    const Component c = p.components[k];
    const Eigen::Index offset_column = p.offset_column[k];
    LinearCursor reference(p.reference.time_s, p.reference.force(c));  // the samples' times increase
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t i = p.samples[j];
      const auto row = static_cast<Eigen::Index>(k * n + j);
      const double s = reference.at(p.measured.time_s[i] - lag_s);
      const double m = p.measured.force(c)[i];
      const double wi = p.weight(c, i);
      shifted(row) = s;
      y(row) = p.fit_gain ? m : m - s;
      w(row) = wi;
      if (p.fit_gain) {
        normal(0, 0) += wi * s * s;
        rhs(0) += wi * s * y(row);
      }
      if (offset_column >= 0) {
        normal(offset_column, offset_column) += wi;
        rhs(offset_column) += wi * y(row);
        if (p.fit_gain) normal(0, offset_column) += wi * s;
      }
    }
  }
  if (p.fit_gain)
    for (Eigen::Index j = 1; j < columns; ++j) normal(j, 0) = normal(0, j);
  LinearSolution solution;
  solution.residuals = y;
  if (columns > 0) {
    solution.parameters = normal.colPivHouseholderQr().solve(rhs);
    solution.inverse_normal = normal.inverse();
    for (std::size_t k = 0; k < components; ++k)
      for (std::size_t j = 0; j < n; ++j) {
        const auto row = static_cast<Eigen::Index>(k * n + j);
        double predicted = p.fit_gain ? solution.parameters(0) * shifted(row) : 0.0;
        if (p.offset_column[k] >= 0) predicted += solution.parameters(p.offset_column[k]);
        solution.residuals(row) -= predicted;
      }
  }
  solution.weights = w;
  solution.rss = solution.residuals.cwiseProduct(solution.residuals).dot(w);
  solution.unweighted_rss = solution.residuals.squaredNorm();
  return solution;
}

// of the weighted residuals sqrt(w) r
double residual_autocorrelation(const LinearSolution& s, std::size_t components, std::size_t n) {
  double numerator = 0.0, denominator = 0.0;
  auto weighted = [&](std::size_t row) {
    const auto r = static_cast<Eigen::Index>(row);
    return std::sqrt(s.weights(r)) * s.residuals(r);
  };
  for (std::size_t k = 0; k < components; ++k)
    for (std::size_t j = 0; j < n; ++j) {
      const double r = weighted(k * n + j);
      denominator += r * r;
      if (j > 0) numerator += r * weighted(k * n + j - 1);
    }
  return denominator > 0.0 ? numerator / denominator : 0.0;
}

}  // namespace

InstrumentalFit fit_instrumental(const Record& reference, const Record& measured,
                                 const InstrumentalFitOptions& options) {
  check_consistent(reference);
  check_consistent(measured);
  if (!options.fit_offset && !options.fit_gain && !options.fit_lag)
    throw std::invalid_argument("instrumental fit: nothing to fit");
  if (reference.size() < 2 || measured.size() < 2) throw std::invalid_argument("instrumental fit: records too short");

  Problem p{reference, measured, {}, {}, options.fit_gain, options.fit_offset, options.weights, {}};
  if (options.weights != nullptr)
    for (const std::vector<double>& w : *options.weights)
      if (!w.empty() && w.size() != measured.size())
        throw std::invalid_argument("instrumental fit: weights do not match the measured samples");
  for (Component c : measured.components())
    if (reference.has(c)) p.components.push_back(c);
  Eigen::Index next_column = options.fit_gain ? 1 : 0;
  for (Component c : p.components)
    p.offset_column.push_back(options.fit_offset && (options.offset_components >> static_cast<unsigned>(c)) & 1u
                                  ? next_column++
                                  : -1);
  const std::size_t offsets = static_cast<std::size_t>(next_column - (options.fit_gain ? 1 : 0));
  if (options.fit_offset && offsets == 0) throw std::invalid_argument("instrumental fit: no component to offset");
  const double step_s = median_time_step_s(measured);
  const double lag_step_s = options.lag_step_s > 0.0 ? options.lag_step_s : 0.25 * step_s;
  // the curvature of the residual is taken one sample either side of the best lag
  const double margin_s = options.fit_lag ? options.max_lag_s + step_s : 0.0;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const double t = measured.time_s[i];
    if (t - margin_s >= reference.time_s.front() && t + margin_s <= reference.time_s.back()) p.samples.push_back(i);
  }
  const std::size_t n = p.samples.size();
  const std::size_t rows = n * p.components.size();
  const std::size_t parameters =
      (options.fit_gain ? 1 : 0) + offsets + (options.fit_lag ? 1 : 0);
  if (n < 10 || rows <= parameters + 2) throw std::invalid_argument("instrumental fit: too few overlapping samples");

  InstrumentalFit fit;
  fit.samples = rows;
  fit.gain.value = 1.0;
  {
    double sum = 0.0;
    for (Component c : p.components)
      for (std::size_t i : p.samples) {
        const double d = measured.force(c)[i] - interpolate_linear(reference.time_s, reference.force(c), measured.time_s[i]);
        sum += d * d;
      }
    fit.rms_before_N = std::sqrt(sum / static_cast<double>(rows));
  }

  double lag_s = 0.0;
  if (options.fit_lag) {
    const auto half = static_cast<long>(std::ceil(options.max_lag_s / lag_step_s));
    std::vector<double> rss(static_cast<std::size_t>(2 * half + 1));
    std::size_t best = 0;
    for (long k = -half; k <= half; ++k) {
      const auto index = static_cast<std::size_t>(k + half);
      rss[index] = solve_at_lag(p, static_cast<double>(k) * lag_step_s).rss;
      if (rss[index] < rss[best]) best = index;
    }
    lag_s = (static_cast<double>(best) - static_cast<double>(half)) * lag_step_s;
    if (best > 0 && best + 1 < rss.size()) {
      const double curvature = rss[best - 1] - 2.0 * rss[best] + rss[best + 1];
      if (curvature > 0.0) lag_s += 0.5 * (rss[best - 1] - rss[best + 1]) / curvature * lag_step_s;
    }
  }

  const LinearSolution solution = solve_at_lag(p, lag_s);
  const double dof = static_cast<double>(rows - parameters);
  const double sigma2 = solution.rss / dof;
  const double rho = std::max(0.0, residual_autocorrelation(solution, p.components.size(), n));
  fit.effective_samples = static_cast<double>(rows) * (1.0 - rho) / (1.0 + rho);
  const double inflation = static_cast<double>(rows) / std::max(fit.effective_samples, 1.0);
  fit.rms_after_N = std::sqrt(solution.unweighted_rss / static_cast<double>(rows));

  if (options.fit_gain)
    fit.gain = {solution.parameters(0), std::sqrt(sigma2 * solution.inverse_normal(0, 0) * inflation), true};
  if (options.fit_offset)
    for (std::size_t k = 0; k < p.components.size(); ++k) {
      const Eigen::Index j = p.offset_column[k];
      if (j < 0) continue;
      fit.offset_N[static_cast<std::size_t>(p.components[k])] = {
          solution.parameters(j), std::sqrt(sigma2 * solution.inverse_normal(j, j) * inflation), true};
    }
  if (options.fit_lag) {
    const double before = solve_at_lag(p, lag_s - step_s).rss;
    const double after = solve_at_lag(p, lag_s + step_s).rss;
    const double second_derivative = (before - 2.0 * solution.rss + after) / (step_s * step_s);
    const double variance = second_derivative > 0.0 ? 2.0 * sigma2 / second_derivative * inflation
                                                    : std::numeric_limits<double>::infinity();
    fit.lag_s = {lag_s, std::sqrt(variance), true};
  }
  return fit;
}

InstrumentalFit fit_sensor_offset(const Record& reference, const Record& measured) {
  InstrumentalFitOptions o;
  o.fit_gain = o.fit_lag = false;
  return fit_instrumental(reference, measured, o);
}

InstrumentalFit fit_sensor_gain(const Record& reference, const Record& measured) {
  InstrumentalFitOptions o;
  o.fit_offset = o.fit_lag = false;
  return fit_instrumental(reference, measured, o);
}

InstrumentalFit fit_time_lag(const Record& reference, const Record& measured, double max_lag_s) {
  InstrumentalFitOptions o;
  o.fit_offset = o.fit_gain = false;
  o.max_lag_s = max_lag_s;
  return fit_instrumental(reference, measured, o);
}

}  // namespace analysis
