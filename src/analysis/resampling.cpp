#include "analysis/resampling.h"

#include <algorithm>
#include <stdexcept>

namespace analysis {

double interpolate_linear(std::span<const double> times_s, std::span<const double> values, double t_s) {
  if (times_s.empty() || times_s.size() != values.size())
    throw std::invalid_argument("interpolate_linear: times and values differ in size or are empty");
  if (t_s <= times_s.front()) return values.front();
  if (t_s >= times_s.back()) return values.back();
  const auto upper = std::upper_bound(times_s.begin(), times_s.end(), t_s);
  const std::size_t j = static_cast<std::size_t>(upper - times_s.begin());
  const double w = (t_s - times_s[j - 1]) / (times_s[j] - times_s[j - 1]);
  return values[j - 1] + w * (values[j] - values[j - 1]);
}

LinearCursor::LinearCursor(std::span<const double> times_s, std::span<const double> values)
    : times_s_(times_s), values_(values) {
  if (times_s.empty() || times_s.size() != values.size())
    throw std::invalid_argument("LinearCursor: times and values differ in size or are empty");
}

double LinearCursor::at(double t_s) {
  if (t_s <= times_s_.front()) return values_.front();
  if (t_s >= times_s_.back()) return values_.back();
  // upper_ becomes upper_bound(t_s): the first time > t_s, which lies in [1, size - 1] here
  if (times_s_[upper_ - 1] > t_s)  // went back: search, as interpolate_linear does
    upper_ = static_cast<std::size_t>(std::upper_bound(times_s_.begin(), times_s_.end(), t_s) - times_s_.begin());
  while (times_s_[upper_] <= t_s) ++upper_;
  const std::size_t j = upper_;
  const double w = (t_s - times_s_[j - 1]) / (times_s_[j] - times_s_[j - 1]);
  return values_[j - 1] + w * (values_[j] - values_[j - 1]);
}

namespace {

std::vector<double> resample_series(std::span<const double> times_s, const std::vector<double>& values,
                                    std::span<const double> targets_s) {
  if (values.empty()) return {};
  std::vector<double> out(targets_s.size());
  for (std::size_t i = 0; i < targets_s.size(); ++i) out[i] = interpolate_linear(times_s, values, targets_s[i]);
  return out;
}

}  // namespace

Record resample_linear(const Record& record, std::span<const double> target_times_s) {
  check_consistent(record);
  if (record.size() < 2) throw std::invalid_argument("resample: the record needs two samples");
  for (std::size_t i = 0; i < target_times_s.size(); ++i) {
    if (i > 0 && !(target_times_s[i] > target_times_s[i - 1]))
      throw std::invalid_argument("resample: target times must be strictly increasing");
    if (target_times_s[i] < record.time_s.front() || target_times_s[i] > record.time_s.back())
      throw std::invalid_argument("resample: target time outside the record's range");
  }
  Record out;
  out.time_s.assign(target_times_s.begin(), target_times_s.end());
  for (Component c : record.components()) out.force(c) = resample_series(record.time_s, record.force(c), target_times_s);
  out.x_m = resample_series(record.time_s, record.x_m, target_times_s);
  out.z_m = resample_series(record.time_s, record.z_m, target_times_s);
  out.pitch_deg = resample_series(record.time_s, record.pitch_deg, target_times_s);
  return out;
}

std::vector<double> times_within(const Record& record, std::span<const double> target_times_s) {
  std::vector<double> inside;
  if (record.size() == 0) return inside;
  for (double t : target_times_s)
    if (t >= record.time_s.front() && t <= record.time_s.back()) inside.push_back(t);
  return inside;
}

}  // namespace analysis
