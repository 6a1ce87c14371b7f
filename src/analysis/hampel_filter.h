// Spike removal by a Hampel filter: a sample that lies more than k robust
// standard deviations from the median of its window is replaced by that
// median. The paper's load-cell records carry sharp spikes from vibration of
// the hydraulic system; a median window passes steps and ramps of the true
// force unchanged, where a low-pass filter would smear both.
//
// Scale: the window's 1.4826 MAD, floored by the record's white-noise level
// (from first differences): on a smooth, almost noise-free stretch the MAD goes
// to zero and curvature alone would otherwise be taken for spikes.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace analysis {

struct HampelOptions {
  std::size_t half_window = 5;   // samples each side: removes spikes up to half_window wide
  double threshold_sigmas = 3.5; // ~5e-4 of Gaussian noise samples touched, each only moved to its median
  double min_scale_N = -1.0;     // floor of the scale; negative: the series' noise from first differences
};

struct HampelResult {
  std::vector<double> values;
  std::vector<std::size_t> replaced;  // indices of the replaced samples, ascending
  double scale_floor = 0.0;           // the floor used
};

HampelResult hampel_filter(std::span<const double> values, const HampelOptions& options = {});

}  // namespace analysis
