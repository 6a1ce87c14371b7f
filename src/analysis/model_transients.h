// Spikes that the model's own records cannot explain.
//
// A DEM record has sharp transients of its own: a grain knocked by the cutting edge (at a
// random time, different in every pile) and a kink of the bucket's path (at the same time
// in every run). The Hampel filter replaces both, so counting what it replaced cannot tell
// a load cell's spike from them (the fine small dig: 6-10 replaced samples in every
// replicate, 8 in a record with two 47-56 N spikes). What tells them apart:
// - time: a transient that a replicate also shows within coincidence_s, in the same force
//   component, is the path's, not the instrument's (records on one clock: aligned by the path);
// - size: a random transient of one more pile is, as often as not, no larger than the
//   largest random one of the replicates in any component (12.8 N on the fine small dig,
//   17.4 N on the small dig);
// - noise: the measurement's own noise makes transients that no replicate (noise-free runs)
//   shows; one beyond 5 sigma of it happens 6e-7 times per sample.
// A transient is an event: neighbouring replaced samples are one, of its largest size. A
// measured event that no replicate shows at its time and that is larger than every random
// event of the replicates by more than 5 noise sigmas (the measured sizes carry the noise:
// twelve 25 N impacts in the measurement and in every run are no spikes) is "beyond the
// model". If the measurement
// is one more pile, its two largest random events both exceed those of R replicates with
// probability about 2/((R+1)(R+2)) (4 % for six): two or more beyond the model name spikes.
// (Counted per component, against that component's largest, the small dig's null record
// had two by chance: one 11 N event of two samples in the lateral force, whose replicates'
// largest was 7.5 N.)
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "analysis/hampel_filter.h"

namespace analysis {

struct Transient {
  double time_s = 0.0;  // on the measured clock
  double size_N = 0.0;  // the sample minus its window's median (the largest of the event)
};

// the events a Hampel filter replaced in values (neighbouring samples are one event), with
// their times; filtered: hampel_filter(values, ...)
std::vector<Transient> transients(std::span<const double> times_s, std::span<const double> values,
                                  const HampelResult& filtered);

struct ModelTransients {
  std::size_t beyond_model = 0;             // measured events the replicates do not explain
  double largest_random_transient_N = 0.0;  // of the replicates, none coinciding with another's
};

// Per force component c: measured[c] the measured record's events, replicates[c][k] those of
// replicate k; noise_sigma_N[c] the measurement's noise.
ModelTransients transients_beyond_model(std::span<const std::vector<Transient>> measured,
                                        std::span<const std::vector<std::vector<Transient>>> replicates,
                                        std::span<const double> noise_sigma_N, double coincidence_s = 0.03);

}  // namespace analysis
