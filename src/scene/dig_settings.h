// The scene's `dig:` and `output:` sections (docs/scene-format.md): how long the dig
// may last and what a run records how often.
#pragma once

#include "scene/config.h"

namespace scene {

struct DigSettings {
  double duration_s = 25.0;             // longest dig, from its start
  double hold_s = 1.0;                  // the run ends after this long in the operator's hold
  double sample_interval_s = 0.01;      // load cells at 100 Hz
  double snapshot_interval_s = 1.0;     // VTK snapshots of the particles; 0: none
  double checkpoint_interval_s = 60.0;  // wall-clock seconds between checkpoints
};

DigSettings read_dig_settings(const Config& cfg);

}  // namespace scene
