#include "analysis/phases.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/robust_statistics.h"

namespace analysis {

std::string_view phase_name(Phase phase) {
  switch (phase) {
    case Phase::approach: return "approach";
    case Phase::penetration: return "penetration";
    case Phase::rotate_and_lift: return "rotate and lift";
    case Phase::separated: return "separated";
  }
  return "?";
}

const PhaseInterval* PhaseSegmentation::find(Phase phase) const {
  for (const PhaseInterval& interval : intervals)
    if (interval.phase == phase) return &interval;
  return nullptr;
}

namespace {

// central difference over +-half_window_s, one-sided at the ends
std::vector<double> rate(std::span<const double> t, std::span<const double> y, double half_window_s) {
  const std::size_t n = t.size();
  std::vector<double> out(n, 0.0);
  // a sample exactly half a window away counts, despite rounding of the times
  const double reach_s = half_window_s * (1.0 + 1e-9);
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t[i] - t[lo] > reach_s) ++lo;
    while (hi + 1 < n && t[hi + 1] - t[i] <= reach_s) ++hi;
    if (hi > lo) out[i] = (y[hi] - y[lo]) / (t[hi] - t[lo]);
  }
  return out;
}

}  // namespace

PhaseSegmentation find_phases(const PhaseSamples& s, const PhaseOptions& options) {
  const std::size_t n = s.time_s.size();
  if (s.x_m.size() != n || s.z_m.size() != n || s.pitch_deg.size() != n || s.resistance_N.size() != n)
    throw std::invalid_argument("phases: all series must have the same number of samples");
  PhaseSegmentation result;
  result.labels.assign(n, Phase::approach);
  if (n == 0) return result;

  // contact: from the first to the last run of min_run_samples above the threshold
  std::size_t contact_begin = n, contact_end = n, run = 0;
  for (std::size_t i = 0; i < n; ++i) {
    run = s.resistance_N[i] > options.contact_threshold_N ? run + 1 : 0;
    if (run >= options.min_run_samples) {
      if (contact_begin == n) contact_begin = i + 1 - run;
      contact_end = i + 1;
    }
  }
  if (contact_begin == n) {
    result.intervals.push_back({Phase::approach, 0, n, s.time_s.front(), s.time_s.back()});
    return result;
  }

  const std::vector<double> vx = rate(s.time_s, s.x_m, options.derivative_half_window_s);
  const std::vector<double> vz = rate(s.time_s, s.z_m, options.derivative_half_window_s);
  const std::vector<double> pitch_rate = rate(s.time_s, s.pitch_deg, options.derivative_half_window_s);
  auto rotating_or_lifting = [&](std::size_t i) {
    return std::abs(pitch_rate[i]) >= options.pitch_rate_threshold_deg_s ||
           (vz[i] >= options.lift_rate_threshold_m_s && vz[i] > std::abs(vx[i]));
  };
  std::size_t lift_begin = contact_end;
  for (std::size_t i = contact_begin; i < contact_end && lift_begin == contact_end; ++i) {
    if (!rotating_or_lifting(i)) continue;
    std::size_t j = i;
    while (j < contact_end && rotating_or_lifting(j) && s.time_s[j] - s.time_s[i] < options.min_phase_duration_s) ++j;
    // sustained for the minimum duration, or until contact ends
    if (j == contact_end || rotating_or_lifting(j)) lift_begin = i;
  }

  const std::array<std::size_t, 5> bounds = {0, contact_begin, lift_begin, contact_end, n};
  for (std::size_t p = 0; p < kAllPhases.size(); ++p) {
    if (bounds[p + 1] <= bounds[p]) continue;
    std::fill(result.labels.begin() + static_cast<std::ptrdiff_t>(bounds[p]),
              result.labels.begin() + static_cast<std::ptrdiff_t>(bounds[p + 1]), kAllPhases[p]);
    result.intervals.push_back(
        {kAllPhases[p], bounds[p], bounds[p + 1], s.time_s[bounds[p]], s.time_s[bounds[p + 1] - 1]});
  }
  return result;
}

PhaseSegmentation find_phases(const Record& record, const PhaseOptions& options) {
  check_consistent(record);
  if (!record.has_trajectory()) throw std::invalid_argument("phases: the record has no trajectory");
  const std::size_t n = record.size();
  std::size_t lead = 0;
  while (lead < n && record.time_s[lead] - record.time_s.front() < options.baseline_window_s) ++lead;
  lead = std::max<std::size_t>(lead, 1);
  std::vector<double> resistance(n, 0.0);
  for (Component c : {Component::horizontal, Component::lateral}) {
    if (!record.has(c)) continue;
    const std::vector<double>& f = record.force(c);
    const double baseline = median(std::span(f.data(), lead));
    for (std::size_t i = 0; i < n; ++i) resistance[i] += (f[i] - baseline) * (f[i] - baseline);
  }
  for (double& r : resistance) r = std::sqrt(r);
  return find_phases(PhaseSamples{record.time_s, record.x_m, record.z_m, record.pitch_deg, resistance}, options);
}

}  // namespace analysis
