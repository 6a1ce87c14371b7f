#include "analysis/report_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/nice_ticks.h"

namespace analysis::plot {

std::vector<PhaseShade> phase_shades(const PhaseSegmentation& phases, const std::vector<double>& time_s) {
  std::vector<PhaseShade> out;
  for (const PhaseInterval& p : phases.intervals) {
    // a phase spans from its first sample to the next phase's first sample
    const double end = p.end < time_s.size() ? time_s[p.end] : time_s.back();
    out.push_back({p.phase, time_s[p.begin], end});
  }
  return out;
}

namespace {

// the live force plot's ticks (render::nice_ticks); a flat series gets one tick at its value
std::vector<double> ticks_over(double lo, double hi, int target) {
  return hi > lo ? render::nice_ticks(lo, hi, target) : std::vector<double>{lo};
}

std::string tick_label(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

Colour phase_colour(Phase p) {
  switch (p) {
    case Phase::approach: return {0.93, 0.93, 0.93};
    case Phase::penetration: return {0.85, 0.92, 1.00};
    case Phase::rotate_and_lift: return {1.00, 0.92, 0.80};
    case Phase::separated: return {0.88, 0.97, 0.88};
  }
  return {1, 1, 1};
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void pad() {
    if (!std::isfinite(lo)) lo = -1, hi = 1;
    if (hi - lo < 1e-9) lo -= 1, hi += 1;
    const double margin = 0.05 * (hi - lo);
    lo -= margin, hi += margin;
  }
};

}  // namespace

void draw_figure(const Figure& figure, const std::string& png_path, const std::string& font_path) {
  render::Font font(font_path);
  Canvas canvas(figure.width_px, figure.height_px, font);
  const Colour ink{0.15, 0.15, 0.15}, grid{0.80, 0.80, 0.80};
  const double left = 90, right = figure.width_px - 30, top = 50, bottom = figure.height_px - 60, gap = 30;

  Range time;
  for (const Panel& p : figure.panels) {
    for (const Line& l : p.lines)
      for (double t : l.time_s) time.add(t);
    for (const Band& b : p.bands)
      for (double t : b.time_s) time.add(t);
  }
  if (!std::isfinite(time.lo)) time.lo = 0, time.hi = 1;
  auto to_x = [&](double t) { return left + (t - time.lo) / (time.hi - time.lo) * (right - left); };

  canvas.text(figure.title, left, 30, 18, ink);
  double weights = 0.0;
  for (const Panel& p : figure.panels) weights += p.height_weight;
  const double usable = bottom - top - gap * static_cast<double>(figure.panels.size() - 1);
  double y_top = top;
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    const Panel& panel = figure.panels[k];
    const double height = usable * panel.height_weight / weights;
    const double y_bottom = y_top + height;
    Range values;
    for (const Line& l : panel.lines)
      for (double v : l.values) values.add(v);
    for (const Band& b : panel.bands) {
      for (double v : b.low) values.add(v);
      for (double v : b.high) values.add(v);
    }
    if (panel.zero_line) values.add(0.0);
    values.pad();
    auto to_y = [&](double v) { return y_bottom - (v - values.lo) / (values.hi - values.lo) * height; };

    for (const PhaseShade& s : figure.phases) {
      const double x0 = std::max(left, to_x(s.begin_s)), x1 = std::min(right, to_x(s.end_s));
      if (x1 > x0) canvas.fill_rect(x0, y_top, x1 - x0, height, phase_colour(s.phase));
      if (k == 0 && x1 - x0 > 60)
        canvas.text(std::string(phase_name(s.phase)), 0.5 * (x0 + x1), y_top + 15, 12, {0.35, 0.35, 0.35},
                    Canvas::Anchor::centre);
    }
    for (double v : ticks_over(values.lo, values.hi, 6)) {
      const double y = to_y(v);
      canvas.polyline({{left, y}, {right, y}}, 1.0, grid);
      canvas.text(tick_label(v), left - 8, y + 5, 13, ink, Canvas::Anchor::right);
    }
    if (panel.zero_line) canvas.polyline({{left, to_y(0)}, {right, to_y(0)}}, 1.5, {0.5, 0.5, 0.5});
    for (double t : ticks_over(time.lo, time.hi, 10)) {
      const double x = to_x(t);
      canvas.polyline({{x, y_top}, {x, y_bottom}}, 1.0, grid);
      if (k + 1 == figure.panels.size()) canvas.text(tick_label(t), x, y_bottom + 18, 13, ink, Canvas::Anchor::centre);
    }
    for (const Band& b : panel.bands) {
      std::vector<Pixel> outline;
      for (std::size_t i = 0; i < b.time_s.size(); ++i) outline.push_back({to_x(b.time_s[i]), to_y(b.high[i])});
      for (std::size_t i = b.time_s.size(); i-- > 0;) outline.push_back({to_x(b.time_s[i]), to_y(b.low[i])});
      canvas.fill_polygon(outline, b.colour, b.alpha);
    }
    for (const Line& l : panel.lines) {
      std::vector<Pixel> points;
      for (std::size_t i = 0; i < l.time_s.size(); ++i) points.push_back({to_x(l.time_s[i]), to_y(l.values[i])});
      canvas.polyline(points, l.width_px, l.colour, l.dash_px);
    }
    // frame and axis title
    canvas.polyline({{left, y_top}, {right, y_top}, {right, y_bottom}, {left, y_bottom}, {left, y_top}}, 1.0, ink);
    canvas.vertical_text(panel.y_title, 22, 0.5 * (y_top + y_bottom), 14, ink);
    // legend, top right of the panel, on a light box so that it reads over the phase shading
    std::size_t entries = 0;
    for (const Band& b : panel.bands) entries += b.label.empty() ? 0 : 1;
    for (const Line& l : panel.lines) entries += l.label.empty() ? 0 : 1;
    if (entries > 0) canvas.fill_rect(right - 238, y_top + 22, 232, 18.0 * static_cast<double>(entries) + 6, {1, 1, 1}, 0.85);
    double ly = y_top + 36;
    for (const Band& b : panel.bands)
      if (!b.label.empty()) {
        canvas.fill_rect(right - 230, ly - 10, 28, 10, b.colour, b.alpha);
        canvas.text(b.label, right - 195, ly, 13, ink), ly += 18;
      }
    for (const Line& l : panel.lines)
      if (!l.label.empty()) {
        canvas.polyline({{right - 230, ly - 5}, {right - 202, ly - 5}}, l.width_px, l.colour, l.dash_px);
        canvas.text(l.label, right - 195, ly, 13, ink), ly += 18;
      }
    y_top = y_bottom + gap;
  }
  canvas.text(figure.x_title, 0.5 * (left + right), figure.height_px - 20, 14, ink, Canvas::Anchor::centre);
  canvas.write_png(png_path);
}

}  // namespace analysis::plot
