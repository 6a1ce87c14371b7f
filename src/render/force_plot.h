// The live force plot: horizontal and vertical force on the bucket versus time up
// to the current frame, measured series dashed in the same axes.
#pragma once

#include <array>
#include <vector>

#include "render/frame.h"
#include "render/nice_ticks.h"
#include "render/overlay_painter.h"

namespace render {


// colours of the two components (shared with the legend and the tests)
inline constexpr Rgb kHorizontalForceColour = {0.00f, 0.45f, 0.70f};
inline constexpr Rgb kVerticalForceColour = {0.84f, 0.37f, 0.00f};

void draw_force_plot(OverlayPainter& painter, const FrameScene& scene, const Rect& area_px);

}  // namespace render
