// A report figure: panels stacked over one time axis, each with lines and
// shaded bands, the phases of the dig shaded behind all panels, a legend, and
// ticks at 1-2-5 steps. Drawn with plot_canvas.h, written as PNG.
#pragma once

#include <string>
#include <vector>

#include "analysis/phases.h"
#include "analysis/plot_canvas.h"

namespace analysis::plot {

struct Line {
  std::string label;  // in the legend; empty: not listed
  std::vector<double> time_s;
  std::vector<double> values;
  Colour colour{0, 0, 0};
  double width_px = 2.0;
  double dash_px = 0.0;
};

struct Band {
  std::string label;
  std::vector<double> time_s;
  std::vector<double> low;
  std::vector<double> high;
  Colour colour{0.5, 0.5, 0.5};
  double alpha = 0.3;
};

struct Panel {
  std::string y_title;  // with unit, e.g. "vertical force (N)"
  std::vector<Band> bands;
  std::vector<Line> lines;
  double height_weight = 1.0;  // share of the figure's height
  bool zero_line = false;
};

struct PhaseShade {
  Phase phase;
  double begin_s = 0.0;
  double end_s = 0.0;
};

struct Figure {
  std::string title;
  std::string x_title = "time since first contact (s)";
  std::vector<Panel> panels;
  std::vector<PhaseShade> phases;
  int width_px = 1200;
  int height_px = 800;
};

// the phase intervals of a segmentation, on the record's times
std::vector<PhaseShade> phase_shades(const PhaseSegmentation& phases, const std::vector<double>& time_s);

// Throws render::FontError if the font is missing, render::ImageFileError if the
// PNG cannot be written.
void draw_figure(const Figure& figure, const std::string& png_path,
                 const std::string& font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");

// colours shared by the reports
inline constexpr Colour kMeasuredColour = {0.10, 0.10, 0.10};
inline constexpr Colour kSimulatedColour = {0.00, 0.45, 0.70};
inline constexpr Colour kExtendedColour = {0.84, 0.37, 0.00};
inline constexpr Colour kResidualColour = {0.80, 0.10, 0.30};

}  // namespace analysis::plot
