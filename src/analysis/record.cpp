#include "analysis/record.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace analysis {

std::string_view component_column(Component c) {
  switch (c) {
    case Component::horizontal: return "fx";
    case Component::vertical: return "fz";
    case Component::lateral: return "fy";
  }
  return "?";
}

std::string_view component_name(Component c) {
  switch (c) {
    case Component::horizontal: return "horizontal";
    case Component::vertical: return "vertical";
    case Component::lateral: return "lateral";
  }
  return "?";
}

std::vector<Component> Record::components() const {
  std::vector<Component> present;
  for (Component c : kAllComponents)
    if (has(c)) present.push_back(c);
  return present;
}

void check_consistent(const Record& record) {
  const std::size_t n = record.size();
  auto require = [n](const std::vector<double>& series, std::string_view name) {
    if (series.size() != n)
      throw std::invalid_argument("record: " + std::string(name) + " has " + std::to_string(series.size()) +
                                  " samples, time has " + std::to_string(n));
  };
  if (!record.has(Component::horizontal) || !record.has(Component::vertical))
    if (n > 0) throw std::invalid_argument("record: horizontal and vertical forces are required");
  for (Component c : record.components()) require(record.force(c), component_column(c));
  if (record.has_trajectory() || !record.z_m.empty() || !record.pitch_deg.empty()) {
    require(record.x_m, "x");
    require(record.z_m, "z");
    require(record.pitch_deg, "pitch");
  }
}

double median_time_step_s(const Record& record) {
  if (record.size() < 2) throw std::invalid_argument("record: need two samples for a time step");
  std::vector<double> dt(record.size() - 1);
  for (std::size_t i = 1; i < record.size(); ++i) dt[i - 1] = record.time_s[i] - record.time_s[i - 1];
  auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  return *mid;
}

}  // namespace analysis
