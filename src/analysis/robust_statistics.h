// Statistics that a few spikes cannot move: medians, MAD, a noise estimate
// from first differences. The load-cell records have hydraulic spikes, so the
// analysis estimates noise and baselines with these rather than mean and std.
#pragma once

#include <span>
#include <vector>

namespace analysis {

// Median of the values (average of the two middle ones for an even count).
// Throws std::invalid_argument on an empty span.
double median(std::span<const double> values);

// Median absolute deviation from the median (not scaled).
double median_absolute_deviation(std::span<const double> values);

// MAD scaled to estimate a Gaussian standard deviation (x 1.4826).
double robust_sigma(std::span<const double> values);

// White-noise standard deviation of a sampled smooth signal, estimated from
// the first differences: the signal's own change per sample is small against
// the noise at 100 Hz, and a difference of two samples carries sqrt(2) sigma.
double noise_sigma_from_differences(std::span<const double> values);

double mean(std::span<const double> values);

// Lag-1 autocorrelation coefficient of the values about their mean (0 for
// fewer than three values or a constant series).
double lag1_autocorrelation(std::span<const double> values);

}  // namespace analysis
