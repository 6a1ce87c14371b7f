// A run finds out at its start that it cannot write its outputs, not after hours of
// simulating: a file is written into the output folder and removed again, and the
// disk's free space is compared with an estimate of what the run will write there.
#pragma once

#include <filesystem>

#include "app/run_settings.h"

namespace app {

// bytes (B) the dig's outputs take, estimated with a margin: forces.csv, the VTK snapshots
// and the checkpoint, with the temporary copies of the files rewritten beside their last
// version, for the particles of the filled pile box (estimate_run_cost). The renderer's
// images and video are not counted.
double estimated_output_bytes(const RunSettings& settings);

// Throws scene::OutputError naming the folder when a file cannot be written into it, or
// when its disk has less free space than needed_bytes (B) less what its files take
// already (a resumed run's outputs so far).
void check_output_space(const std::filesystem::path& folder, double needed_bytes);

}  // namespace app
