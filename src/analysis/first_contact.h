// When the bucket first touches the pile, found from the force record alone
// (the paper's time 0).
//
// 1. Baseline: the record must begin with the bucket in the air. Over the
//    leading window the median of each component is its baseline (robust to
//    spikes), and the magnitude m(t) = |F(t) - baseline| has a noise level
//    median(m) + k * 1.4826 MAD(m) (k = threshold_sigmas), floored at
//    min_threshold_N.
// 2. Detection: the first sample from which m stays above that level for
//    persistence_samples in a row (a lone spike does not count).
// 3. Refinement: thresholding alone is late by (threshold / rise rate), many
//    samples when the force rises slowly against the noise. The force is
//    projected on its direction at detection (so the noise averages to zero
//    before contact, unlike a magnitude), and a hinge b + s * max(0, t - t0) is
//    fitted by least squares over the samples up to where m first reaches
//    refine_level_factor x the detection level (and as many before the corner);
//    t0 is searched on a grid of one tenth of a sample. The estimate is the hinge's t0.
#pragma once

#include <cstddef>

#include "analysis/record.h"

namespace analysis {

struct FirstContactOptions {
  double leading_window_s = 1.0;     // bucket in the air for at least this long
  std::size_t min_leading_samples = 20;
  double threshold_sigmas = 6.0;
  double min_threshold_N = 1.0;      // for a noise-free record
  std::size_t persistence_samples = 5;
  double refine_level_factor = 8.0;
};

struct FirstContact {
  double time_s = 0.0;             // refined contact time, in the record's clock
  std::size_t index = 0;           // first sample at or after time_s
  std::size_t detection_index = 0; // first sample above the threshold (step 2)
  PerComponent baseline_N{};       // median of the leading window (0 for absent components)
  double noise_level_N = 0.0;      // median of m over the leading window
  double threshold_N = 0.0;        // detection level of m
};

// Throws std::invalid_argument when the record is too short for the leading
// window or the force never rises above the noise (no contact).
FirstContact find_first_contact(const Record& record, const FirstContactOptions& options = {});

}  // namespace analysis
