#include "scene/config_range.h"

#include <cmath>
#include <charconv>

namespace scene {

bool Range::is_any() const { return std::isinf(min) && min < 0 && std::isinf(max) && max > 0; }

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above_min = min_inclusive ? v >= min : v > min;
  const bool below_max = max_inclusive ? v <= max : v < max;
  return above_min && below_max;
}

std::string Range::describe() const {
  if (is_any()) return {};
  auto bound = [](double b) { return std::isinf(b) ? std::string(b < 0 ? "-inf" : "inf") : format_number(b); };
  std::string out;
  out += min_inclusive && !std::isinf(min) ? '[' : '(';
  out += bound(min);
  out += ", ";
  out += bound(max);
  out += max_inclusive && !std::isinf(max) ? ']' : ')';
  return out;
}

std::string format_number(double v) {
  char buf[32];
  // shortest text that reads back exactly
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

}  // namespace scene
