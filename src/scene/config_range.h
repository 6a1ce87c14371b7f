// The allowed interval of a numeric configuration value, e.g. Range{0, 60} for an
// angle in degrees or Range::positive() for a stiffness.
#pragma once

#include <limits>
#include <string>

namespace scene {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  static Range any() { return {}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, true}; }
  // (0, inf): lengths, masses, stiffnesses, time steps
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }

  bool is_any() const;
  bool contains(double v) const;
  // "[0, 60]", "(0, inf)", "" for any()
  std::string describe() const;
};

// Shortest text that reads back to the same double ("0.1", "1e-05", "35").
std::string format_number(double v);

}  // namespace scene
