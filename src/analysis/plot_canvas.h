// A small CPU raster for report plots: anti-aliased thick lines, translucent
// rectangles and polygons, text from the render library's FreeType glyph atlases,
// written as PNG by the render library. No GL context: reports are made on
// machines without a GPU or display, and a plot needs nothing a CPU cannot draw.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/font.h"
#include "render/image.h"

namespace analysis::plot {

using Colour = std::array<double, 3>;  // 0..1 per channel (sRGB, as written)

struct Pixel {
  double x = 0.0, y = 0.0;  // px, origin top left
};

class Canvas {
 public:
  Canvas(int width_px, int height_px, render::Font& font);

  void fill_rect(double x, double y, double width, double height, Colour colour, double alpha = 1.0);
  // a simple polygon (even-odd rule), e.g. a band between two curves
  void fill_polygon(const std::vector<Pixel>& points, Colour colour, double alpha = 1.0);
  // dash_px > 0: dashes and gaps of that length
  void polyline(const std::vector<Pixel>& points, double width_px, Colour colour, double dash_px = 0.0);
  enum class Anchor { left, centre, right };
  // baseline_y: the text's baseline
  void text(const std::string& s, double x, double baseline_y, int pixel_size, Colour colour,
            Anchor anchor = Anchor::left);
  // turned 90 degrees counter-clockwise, centred on (x, y): y-axis titles
  void vertical_text(const std::string& s, double x, double y, int pixel_size, Colour colour);

  const render::Image& image() const { return image_; }
  void write_png(const std::string& path) const;

 private:
  void blend(int x, int y, Colour colour, double alpha);
  void segment(Pixel a, Pixel b, double width_px, Colour colour);

  render::Image image_;
  render::Font& font_;
};

}  // namespace analysis::plot
