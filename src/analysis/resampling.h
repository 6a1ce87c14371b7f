// Linear resampling of a record onto other times, e.g. the simulation's
// recording times, so that measured and simulated samples pair one to one.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "analysis/record.h"

namespace analysis {

// Value of the piecewise-linear interpolant through (times_s, values) at t_s.
// times_s strictly increasing; t_s outside their range takes the end value.
double interpolate_linear(std::span<const double> times_s, std::span<const double> values, double t_s);

// The same interpolant for queries that mostly increase (a record shifted by a lag):
// it walks from the last query's interval instead of searching from scratch, and
// returns the same bits as interpolate_linear (the same interval, the same formula).
class LinearCursor {
 public:
  LinearCursor(std::span<const double> times_s, std::span<const double> values);
  double at(double t_s);

 private:
  std::span<const double> times_s_, values_;
  std::size_t upper_ = 1;  // the first index whose time exceeds the last query (>= 1)
};

// Every series of the record at the given times. The targets must be
// increasing and within the record's time range (std::invalid_argument
// otherwise: extrapolating a measurement invents data).
Record resample_linear(const Record& record, std::span<const double> target_times_s);

// The targets that lie within the record's time range (for a simulation that
// ran longer or started earlier than the measurement).
std::vector<double> times_within(const Record& record, std::span<const double> target_times_s);

}  // namespace analysis
