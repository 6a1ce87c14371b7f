// Linear resampling of a record onto other times, e.g. the simulation's
// recording times, so that measured and simulated samples pair one to one.
#pragma once

#include <span>
#include <vector>

#include "analysis/record.h"

namespace analysis {

// Value of the piecewise-linear interpolant through (times_s, values) at t_s.
// times_s strictly increasing; t_s outside their range takes the end value.
double interpolate_linear(std::span<const double> times_s, std::span<const double> values, double t_s);

// Every series of the record at the given times. The targets must be
// increasing and within the record's time range (std::invalid_argument
// otherwise: extrapolating a measurement invents data).
Record resample_linear(const Record& record, std::span<const double> target_times_s);

// The targets that lie within the record's time range (for a simulation that
// ran longer or started earlier than the measurement).
std::vector<double> times_within(const Record& record, std::span<const double> target_times_s);

}  // namespace analysis
