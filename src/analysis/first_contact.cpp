#include "analysis/first_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/robust_statistics.h"

namespace analysis {

namespace {

std::size_t leading_sample_count(const Record& record, const FirstContactOptions& options) {
  std::size_t n = 0;
  while (n < record.size() && record.time_s[n] - record.time_s.front() < options.leading_window_s) ++n;
  return std::max(n, options.min_leading_samples);
}

// least-squares residual of y ~ b + s * max(0, t - t0) over the samples
double hinge_residual(const std::vector<double>& t, const std::vector<double>& y, std::size_t begin, std::size_t end,
                      double t0) {
  double n = 0, sh = 0, shh = 0, sy = 0, shy = 0, syy = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const double h = std::max(0.0, t[i] - t0);
    n += 1;
    sh += h;
    shh += h * h;
    sy += y[i];
    shy += h * y[i];
    syy += y[i] * y[i];
  }
  const double det = n * shh - sh * sh;
  if (det <= 0.0) return std::numeric_limits<double>::infinity();
  const double b = (shh * sy - sh * shy) / det;
  const double s = (n * shy - sh * sy) / det;
  // residual sum of squares from the normal equations
  return syy - b * sy - s * shy;
}

}  // namespace

FirstContact find_first_contact(const Record& record, const FirstContactOptions& options) {
  check_consistent(record);
  const std::size_t n = record.size();
  const std::size_t lead = leading_sample_count(record, options);
  if (n < lead + options.persistence_samples)
    throw std::invalid_argument("first contact: record shorter than the leading window");

  FirstContact contact;
  const std::vector<Component> components = record.components();
  for (Component c : components) {
    const std::vector<double>& f = record.force(c);
    contact.baseline_N[static_cast<std::size_t>(c)] = median(std::span(f.data(), lead));
  }
  std::vector<double> magnitude(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (Component c : components) {
      const double d = record.force(c)[i] - contact.baseline_N[static_cast<std::size_t>(c)];
      sum += d * d;
    }
    magnitude[i] = std::sqrt(sum);
  }
  const std::span<const double> leading(magnitude.data(), lead);
  contact.noise_level_N = median(leading);
  contact.threshold_N =
      contact.noise_level_N + std::max(options.threshold_sigmas * robust_sigma(leading), options.min_threshold_N);

  // detection: first run of persistence_samples above the threshold
  std::size_t run = 0;
  bool found = false;
  for (std::size_t i = lead; i < n && !found; ++i) {
    run = magnitude[i] > contact.threshold_N ? run + 1 : 0;
    if (run == options.persistence_samples) {
      contact.detection_index = i + 1 - run;
      found = true;
    }
  }
  if (!found) throw std::invalid_argument("first contact: the force never rises above the noise");

  // refinement window ends where the rise is well established
  const double refine_level =
      contact.noise_level_N + options.refine_level_factor * (contact.threshold_N - contact.noise_level_N);
  std::size_t end = contact.detection_index;
  while (end < n && magnitude[end] < refine_level) ++end;
  end = std::min(n, end + 1);

  // direction of the rise, from the detected samples up to the window's end
  PerComponent direction{};
  for (std::size_t i = contact.detection_index; i < end; ++i)
    for (Component c : components) {
      const auto k = static_cast<std::size_t>(c);
      direction[k] += record.force(c)[i] - contact.baseline_N[k];
    }
  const double norm = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
  std::vector<double> projected(end, 0.0);
  for (std::size_t i = 0; i < end; ++i)
    for (Component c : components) {
      const auto k = static_cast<std::size_t>(c);
      projected[i] += (record.force(c)[i] - contact.baseline_N[k]) * direction[k] / norm;
    }

  // Grid search of the hinge's corner before detection. The rise from the
  // corner to detection spans about 1/(refine_level_factor - 1) of the rise from
  // detection to the window's end; twice that (plus a margin) bounds the search,
  // and as many samples again before it pin the baseline, which keeps the cost
  // independent of how long the approach was.
  constexpr int kSubSteps = 10;
  const std::size_t rise = end - contact.detection_index;
  const std::size_t reach = 2 * rise + options.persistence_samples + 10;
  const std::size_t first = std::max(lead > 0 ? lead - 1 : 0, contact.detection_index > reach ? contact.detection_index - reach : 0);
  const std::size_t fit_begin = first > end - first ? first - (end - first) : 0;
  double best_t0 = record.time_s[contact.detection_index];
  double best_rss = std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i < contact.detection_index; ++i) {
    const double dt = record.time_s[i + 1] - record.time_s[i];
    for (int k = 0; k < kSubSteps; ++k) {
      const double t0 = record.time_s[i] + dt * k / kSubSteps;
      const double rss = hinge_residual(record.time_s, projected, fit_begin, end, t0);
      if (rss < best_rss) {
        best_rss = rss;
        best_t0 = t0;
      }
    }
  }
  contact.time_s = best_t0;
  contact.index = static_cast<std::size_t>(
      std::lower_bound(record.time_s.begin(), record.time_s.end(), best_t0) - record.time_s.begin());
  return contact;
}

}  // namespace analysis
