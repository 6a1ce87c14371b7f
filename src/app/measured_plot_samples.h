// A measured record as the force plot draws it (`bucketdem run --measured`, `bucketdem
// render --measured`): despiked, time 0 at its first contact, horizontal and vertical.
#pragma once

#include <filesystem>
#include <vector>

#include "render/frame.h"

namespace app {

// Throws analysis::ValidationError naming the file, row and column of bad data.
std::vector<render::ForceSample> measured_plot_samples(const std::filesystem::path& file);

}  // namespace app
