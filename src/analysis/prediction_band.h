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
#include <vector>

namespace analysis {

// p: the share of Gaussian draws within +-k sigma: k = 2 -> 0.9545
double gaussian_coverage(double k_sigmas);

// f above for n >= 2 replicates and coverage p in (0, 1); f -> k as n grows when p is
// gaussian_coverage(k). Throws std::invalid_argument otherwise.
double prediction_factor(std::size_t replicates, double coverage);

// The replicates' mean and the standard deviation of one more draw about it, s sqrt(1 + 1/n)
// (s the sample std; 0 for fewer than two values): a side figure of a pile, such as its bulk
// unit weight, compared with a measurement.
struct ReplicateSpread {
  double mean = 0.0;
  double one_more = 0.0;
};
ReplicateSpread replicate_spread(const std::vector<double>& values);

}  // namespace analysis
