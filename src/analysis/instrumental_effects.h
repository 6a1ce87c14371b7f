// The catalogue's instrumental effects, as pure functions on a record: what a
// load cell and its data acquisition do to the true forces. The names are the
// catalogue's (issue 4) and are used by scripts: sensor_offset, sensor_gain,
// time_lag, spikes; plus sensor_noise for synthetic data.
//
// Order for a combined model (the one instrumental_fit.h fits):
//   measured(t) = gain * true(t - lag) + offset (+ noise, spikes)
// i.e. apply time_lag, then sensor_gain, then sensor_offset.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/record.h"

namespace analysis::instrumental {

// Adds offset_N[c] to each present force component.
Record sensor_offset(const Record& record, const PerComponent& offset_N);

// Multiplies every force component by gain (one load-cell calibration factor).
Record sensor_gain(const Record& record, double gain);

// Delays the force record by lag_s relative to the trajectory: the force at t
// becomes the original force at t - lag_s (linear interpolation; before the
// first sample the first value holds). A negative lag advances it.
Record time_lag(const Record& record, double lag_s);

struct SpikeOptions {
  std::size_t count = 5;
  double amplitude_N = 50.0;    // each spike's size is uniform in [0.5, 1] x amplitude
  std::size_t width_samples = 1;
  std::uint64_t seed = 1;
};

// Adds spikes of random sign to randomly chosen samples and components (as the
// rig's hydraulic vibration did). The start index of each spike is written to
// positions if given, in the order drawn.
Record spikes(const Record& record, const SpikeOptions& options, std::vector<std::size_t>* positions = nullptr);

// Adds white Gaussian noise of sigma_N to every force component, seeded.
Record sensor_noise(const Record& record, double sigma_N, std::uint64_t seed);

}  // namespace analysis::instrumental
