// A grid of panels (e.g. the paper's Figure 10: six side views at T = 0 ... 22 s),
// each panel already carrying its own time stamp from the renderer.
#pragma once

#include <vector>

#include "render/image.h"

namespace render {

struct MontageSettings {
  int columns = 2;
  int gap_px = 6;
  Rgba8 background = {255, 255, 255, 255};
};

// panels of different sizes are placed in cells as large as the largest; throws
// std::invalid_argument if there are no panels
Image montage(const std::vector<Image>& panels, const MontageSettings& settings = {});

}  // namespace render
