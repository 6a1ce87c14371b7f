// Marks on the 3-D view: the "T = 8.8 s" stamp, the scale bar, the colour legend.
#pragma once

#include "render/colouring.h"
#include "render/overlay_painter.h"

namespace render {

// "T = 8.8 s": one decimal, like the paper's Figure 10
std::string time_stamp_text(double time_s);

void draw_time_stamp(OverlayPainter& painter, double time_s, const Rect& view_px);

// the scale bar's length (m): the largest 1, 2 or 5 x 10^k m within 15 % of the view's
// width, so a reader can read it against the grains and the bucket; 0 for no width
double scale_bar_length_m(double view_width_m);

// "0.1 m", "0.05 m", "2 m": the length as the bar's label
std::string scale_bar_label(double length_m);

// a bar of scale_bar_length_m at the view's scale (orthographic views), its length beside it,
// top left on the time stamp's line
void draw_scale_bar(OverlayPainter& painter, double pixels_per_metre, const Rect& view_px);

// colour bar (height, speed) or shape swatches, top right
void draw_legend(OverlayPainter& painter, const ParticleColouring& colouring, const FrameScene& scene,
                 const RenderSettings& settings, const Rect& view_px);

}  // namespace render
