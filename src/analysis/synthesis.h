// Synthetic measured data from a "truth" simulation run: what a load-cell rig
// would have recorded of that dig, with hidden instrumental effects (time_lag,
// sensor_gain, sensor_offset, then white noise and spikes, in that order:
// instrumental_effects.h), on a rig's clock (t = 0 at the start of the record,
// at least lead_s of the bucket in the air before contact), with the metadata a
// lab would write (the truth pile's height, slope and bulk unit weight).
//
// Physical effects are not applied here: the truth run is made with them
// (`bucketdem run --set KEY=VALUE`), and the run's overrides must show it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/effect_catalogue.h"
#include "analysis/measured_metadata.h"
#include "analysis/record.h"
#include "analysis/simulation_run.h"
#include "scene/json_file.h"

namespace analysis {

struct SynthesisOptions {
  std::vector<EffectAssignment> effects;
  PerComponent noise_sigma_N{0.5, 0.5, 0.5};  // white noise per component (N)
  std::size_t spikes = 0;                     // added in addition to a `spikes=K` effect
  double spike_amplitude_N = 60.0;
  std::uint64_t seed = 1;
  double lead_s = 1.5;  // air time before contact the record must have (preprocessing needs 1 s)
};

struct SyntheticMeasurement {
  Record record;
  MeasuredMetadata metadata;
  scene::Json truth;  // the hidden effects and seeds, for the test that checks a diagnosis
};

// Throws std::invalid_argument naming the problem, e.g. a physical effect the run
// was not made with, or a run too short to pad.
SyntheticMeasurement synthesize(const SimulationRun& truth, const SynthesisOptions& options);

// the truth file beside a synthetic record: M.csv -> M.truth.json
std::filesystem::path truth_path_for(const std::filesystem::path& csv_path);

}  // namespace analysis
