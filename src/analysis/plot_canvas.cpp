#include "analysis/plot_canvas.h"

#include <algorithm>
#include <cmath>

#include "render/png_io.h"

namespace analysis::plot {

Canvas::Canvas(int width_px, int height_px, render::Font& font)
    : image_(width_px, height_px, {255, 255, 255, 255}), font_(font) {}

void Canvas::blend(int x, int y, Colour colour, double alpha) {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || alpha <= 0.0) return;
  alpha = std::min(alpha, 1.0);
  std::uint8_t* p = image_.pixel(x, y);
  for (int c = 0; c < 3; ++c) {
    const double v = (1.0 - alpha) * p[c] + alpha * 255.0 * std::clamp(colour[c], 0.0, 1.0);
    p[c] = static_cast<std::uint8_t>(std::lround(v));
  }
}

void Canvas::fill_rect(double x, double y, double width, double height, Colour colour, double alpha) {
  // partial coverage at the edges, so thin phase boundaries do not flicker between pixels
  const int x0 = static_cast<int>(std::floor(x)), x1 = static_cast<int>(std::ceil(x + width));
  const int y0 = static_cast<int>(std::floor(y)), y1 = static_cast<int>(std::ceil(y + height));
  for (int py = y0; py < y1; ++py) {
    const double cy = std::min<double>(py + 1, y + height) - std::max<double>(py, y);
    for (int px = x0; px < x1; ++px) {
      const double cx = std::min<double>(px + 1, x + width) - std::max<double>(px, x);
      if (cx > 0 && cy > 0) blend(px, py, colour, alpha * cx * cy);
    }
  }
}

void Canvas::fill_polygon(const std::vector<Pixel>& points, Colour colour, double alpha) {
  if (points.size() < 3) return;
  double top = points[0].y, bottom = points[0].y;
  for (const Pixel& p : points) top = std::min(top, p.y), bottom = std::max(bottom, p.y);
  const int y0 = std::max(0, static_cast<int>(std::floor(top)));
  const int y1 = std::min(image_.height - 1, static_cast<int>(std::ceil(bottom)));
  std::vector<double> crossings;
  for (int py = y0; py <= y1; ++py) {
    const double sy = py + 0.5;  // scanline through the pixel centres
    crossings.clear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Pixel& a = points[i];
      const Pixel& b = points[(i + 1) % points.size()];
      if ((a.y <= sy) != (b.y <= sy)) crossings.push_back(a.x + (sy - a.y) / (b.y - a.y) * (b.x - a.x));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2)
      fill_rect(crossings[i], py, crossings[i + 1] - crossings[i], 1.0, colour, alpha);
  }
}

void Canvas::segment(Pixel a, Pixel b, double width_px, Colour colour) {
  // coverage from the distance to the segment: 1 inside half the width, a 1 px ramp outside
  const double half = 0.5 * width_px;
  const int x0 = static_cast<int>(std::floor(std::min(a.x, b.x) - half - 1));
  const int x1 = static_cast<int>(std::ceil(std::max(a.x, b.x) + half + 1));
  const int y0 = static_cast<int>(std::floor(std::min(a.y, b.y) - half - 1));
  const int y1 = static_cast<int>(std::ceil(std::max(a.y, b.y) + half + 1));
  const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
  for (int py = std::max(0, y0); py <= std::min(image_.height - 1, y1); ++py)
    for (int px = std::max(0, x0); px <= std::min(image_.width - 1, x1); ++px) {
      const double cx = px + 0.5 - a.x, cy = py + 0.5 - a.y;
      const double u = length2 > 0 ? std::clamp((cx * dx + cy * dy) / length2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(cx - u * dx, cy - u * dy);
      const double coverage = std::clamp(half + 0.5 - d, 0.0, 1.0);
      // max-blend per segment would need a coverage buffer; joints overlap a little, invisible at 2 px
      if (coverage > 0) blend(px, py, colour, coverage);
    }
}

void Canvas::polyline(const std::vector<Pixel>& points, double width_px, Colour colour, double dash_px) {
  double along = 0.0;  // arc length, for dashes
  for (std::size_t i = 1; i < points.size(); ++i) {
    Pixel a = points[i - 1];
    const Pixel b = points[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (!std::isfinite(length)) continue;
    if (dash_px <= 0.0) {
      segment(a, b, width_px, colour);
      continue;
    }
    double done = 0.0;
    while (done < length) {
      const double in_period = std::fmod(along, 2.0 * dash_px);
      const double step = std::min(length - done, (in_period < dash_px ? dash_px : 2.0 * dash_px) - in_period);
      const Pixel p{a.x + (b.x - a.x) * (done + step) / length, a.y + (b.y - a.y) * (done + step) / length};
      if (in_period < dash_px) segment(a, p, width_px, colour);
      a = p;
      done += step;
      along += step;
    }
  }
}

void Canvas::text(const std::string& s, double x, double baseline_y, int pixel_size, Colour colour, Anchor anchor) {
  const render::GlyphAtlas& atlas = font_.atlas(pixel_size);
  const double width = atlas.text_width(s);
  double pen = anchor == Anchor::left ? x : anchor == Anchor::centre ? x - 0.5 * width : x - width;
  const int base = static_cast<int>(std::lround(baseline_y));
  for (unsigned char ch : s) {
    const render::Glyph& g = atlas.glyphs[ch < 128 ? ch : '?'];
    const int left = static_cast<int>(std::lround(pen)) + g.bearing_x;
    const int top = base - g.bearing_y;
    for (int gy = 0; gy < g.height; ++gy)
      for (int gx = 0; gx < g.width; ++gx) {
        const std::uint8_t cover =
            atlas.coverage[static_cast<std::size_t>(g.atlas_y + gy) * static_cast<std::size_t>(atlas.width) +
                           static_cast<std::size_t>(g.atlas_x + gx)];
        if (cover) blend(left + gx, top + gy, colour, cover / 255.0);
      }
    pen += g.advance;
  }
}

void Canvas::vertical_text(const std::string& s, double x, double y, int pixel_size, Colour colour) {
  const render::GlyphAtlas& atlas = font_.atlas(pixel_size);
  // glyph (gx, gy) of horizontal text goes to (x + gy', y - gx'): a turn counter-clockwise
  double pen = -0.5 * atlas.text_width(s);
  const double base = 0.5 * (atlas.ascender - 0.25 * atlas.line_height);
  for (unsigned char ch : s) {
    const render::Glyph& g = atlas.glyphs[ch < 128 ? ch : '?'];
    for (int gy = 0; gy < g.height; ++gy)
      for (int gx = 0; gx < g.width; ++gx) {
        const std::uint8_t cover =
            atlas.coverage[static_cast<std::size_t>(g.atlas_y + gy) * static_cast<std::size_t>(atlas.width) +
                           static_cast<std::size_t>(g.atlas_x + gx)];
        const double hx = pen + g.bearing_x + gx;  // along the text
        const double hy = gy - g.bearing_y + base;  // below the baseline, shifted to centre
        if (cover) blend(static_cast<int>(std::lround(x + hy)), static_cast<int>(std::lround(y - hx)), colour, cover / 255.0);
      }
    pen += g.advance;
  }
}

void Canvas::write_png(const std::string& path) const { render::write_png(image_, path); }

}  // namespace analysis::plot
