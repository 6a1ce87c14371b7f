// Marks on the 3-D view: the "T = 8.8 s" stamp, the 10 cm scale bar, the colour legend.
#pragma once

#include "render/colouring.h"
#include "render/overlay_painter.h"

namespace render {

// "T = 8.8 s": one decimal, like the paper's Figure 10
std::string time_stamp_text(double time_s);

void draw_time_stamp(OverlayPainter& painter, double time_s, const Rect& view_px);

// a bar of 0.1 m at the view's scale, bottom left
void draw_scale_bar(OverlayPainter& painter, double pixels_per_metre, const Rect& view_px);

// colour bar (height, speed) or shape swatches, top right
void draw_legend(OverlayPainter& painter, const ParticleColouring& colouring, const FrameScene& scene,
                 const RenderSettings& settings, const Rect& view_px);

}  // namespace render
