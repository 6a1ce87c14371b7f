#include "analysis/metrics.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace analysis {

const ComponentMetrics* PhaseMetrics::find(Component c) const {
  for (const ComponentMetrics& m : components)
    if (m.component == c) return &m;
  return nullptr;
}

const PhaseMetrics* MetricsTable::find(Phase phase) const {
  for (const PhaseMetrics& m : phases)
    if (m.phase == phase) return &m;
  return nullptr;
}

std::vector<Component> common_components(const Record& a, const Record& b) {
  check_consistent(a);
  check_consistent(b);
  if (a.size() != b.size()) throw std::invalid_argument("records differ in length: resample first");
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a.time_s[i] - b.time_s[i]) > 1e-9) throw std::invalid_argument("records differ in time: resample first");
  std::vector<Component> both;
  for (Component c : a.components())
    if (b.has(c)) both.push_back(c);
  return both;
}

namespace {

std::size_t largest_magnitude_index(const std::vector<double>& values, std::size_t begin, std::size_t end) {
  std::size_t best = begin;
  for (std::size_t i = begin; i < end; ++i)
    if (std::abs(values[i]) > std::abs(values[best])) best = i;
  return best;
}

}  // namespace

ComponentMetrics component_metrics(const Record& measured, const Record& simulated, Component c, std::size_t begin,
                                   std::size_t end) {
  if (end <= begin || end > measured.size()) throw std::invalid_argument("metrics: empty or out-of-range interval");
  const std::vector<double>& m = measured.force(c);
  const std::vector<double>& s = simulated.force(c);
  ComponentMetrics out;
  out.component = c;
  out.samples = end - begin;
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const double r = s[i] - m[i];
    sum += r;
    sum_squares += r * r;
  }
  const auto n = static_cast<double>(out.samples);
  out.bias_N = sum / n;
  out.rmse_N = std::sqrt(sum_squares / n);
  const std::size_t peak_m = largest_magnitude_index(m, begin, end);
  const std::size_t peak_s = largest_magnitude_index(s, begin, end);
  out.peak_measured_N = m[peak_m];
  out.peak_simulated_N = s[peak_s];
  out.peak_ratio = out.peak_measured_N != 0.0 ? out.peak_simulated_N / out.peak_measured_N
                                              : std::numeric_limits<double>::quiet_NaN();
  out.peak_time_measured_s = measured.time_s[peak_m];
  out.peak_time_simulated_s = simulated.time_s[peak_s];
  out.peak_shift_s = out.peak_time_simulated_s - out.peak_time_measured_s;
  return out;
}

MetricsTable compute_metrics(const Record& measured, const Record& simulated, const PhaseSegmentation& phases,
                             double payload_window_s) {
  const std::vector<Component> components = common_components(measured, simulated);
  if (phases.labels.size() != measured.size()) throw std::invalid_argument("metrics: phases do not match the record");
  const std::size_t n = measured.size();
  if (n == 0) throw std::invalid_argument("metrics: empty records");
  MetricsTable table;
  for (Component c : components) table.whole.components.push_back(component_metrics(measured, simulated, c, 0, n));
  for (const PhaseInterval& interval : phases.intervals) {
    PhaseMetrics pm;
    pm.phase = interval.phase;
    for (Component c : components)
      pm.components.push_back(component_metrics(measured, simulated, c, interval.begin, interval.end));
    table.phases.push_back(std::move(pm));
  }
  // payload: samples within the last window_s of the record
  table.payload.window_s = payload_window_s;
  const double from_s = measured.time_s.back() - payload_window_s;
  double sum_m = 0.0, sum_s = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (measured.time_s[i] >= from_s - 1e-9) {
      sum_m += measured.force(Component::vertical)[i];
      sum_s += simulated.force(Component::vertical)[i];
      ++count;
    }
  table.payload.measured_N = sum_m / static_cast<double>(count);
  table.payload.simulated_N = sum_s / static_cast<double>(count);
  table.payload.difference_N = table.payload.simulated_N - table.payload.measured_N;
  return table;
}

}  // namespace analysis
