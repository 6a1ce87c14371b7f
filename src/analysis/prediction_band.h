// How wide a band of n replicate runs must be to hold the next realisation.
//
// A measurement is one more draw of the pile's chaos. With the replicates' mean m and
// sample std s, the next draw x satisfies (x - m) / (s sqrt(1 + 1/n)) ~ Student t with
// n - 1 degrees of freedom (Gaussian scatter), so the band m +- f s with
//   f = t_{n-1}((1 + p) / 2) sqrt(1 + 1/n)
// holds it with probability p. mean +- 2 s, the usual choice, holds it with probability
// 0.77 for n = 3 and 0.88 for n = 6 (not 0.95): with few replicates, s itself is uncertain.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace analysis {

// p: the share of Gaussian draws within +-k sigma: k = 2 -> 0.9545
double gaussian_coverage(double k_sigmas);

// The variance of the mean of `new_draws` more draws about the mean of n replicates, in units
// of one draw's variance: 1/new_draws + 1/n (1 + 1/n for one measurement; a series of K
// records of the rig, each on its own pile, averages its piles' chaos down as 1/K).
// Throws std::invalid_argument for n or new_draws of 0.
double new_draws_variance_factor(std::size_t replicates, std::size_t new_draws);

// f above for n >= 2 replicates and coverage p in (0, 1), with sqrt(1 + 1/n) replaced by
// sqrt(new_draws_variance_factor) when the band is to hold the mean of new_draws more draws;
// f -> k as n grows when p is gaussian_coverage(k) and new_draws is 1. Throws
// std::invalid_argument otherwise.
double prediction_factor(std::size_t replicates, double coverage, std::size_t new_draws = 1);

// t_{n-1}((1 + p) / 2): the factor on a standard error estimated from n values for coverage p
double student_t_factor(std::size_t values, double coverage);

// The mean and the sample variance (n - 1 in the denominator; 0 for fewer than two values).
struct SampleMoments {
  double mean = 0.0;
  double variance = 0.0;
};
SampleMoments sample_moments(std::span<const double> values);

// The replicates' mean and the standard deviation about it of the mean of new_draws more
// draws, s sqrt(1/new_draws + 1/n) (s the sample std; 0 for fewer than two values): a side
// figure of a pile, such as its bulk unit weight, compared with a measurement.
struct ReplicateSpread {
  double mean = 0.0;
  double next_sigma = 0.0;
};
ReplicateSpread replicate_spread(const std::vector<double>& values, std::size_t new_draws = 1);

// The half-width that holds mean(new draws) - mean(replicates) with probability `coverage`
// when both come from piles of the same mean (a null test of a difference of means, such as
// a series' phase mean against the runs'). With at least three new values their own sample
// std is their scatter (Welch's t with Welch-Satterthwaite degrees of freedom: a rig's piles
// may scatter otherwise than the model's); with fewer, the replicates' std stands for the
// scatter of the mean of `new_draws` draws (Student t with n - 1 degrees of freedom: the
// prediction_factor above times the replicates' std). Needs n >= 2 replicates.
double mean_difference_half_width(std::span<const double> replicates, std::span<const double> new_values,
                                  std::size_t new_draws, double coverage);

}  // namespace analysis
