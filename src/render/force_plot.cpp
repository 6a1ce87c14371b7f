#include "render/force_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace render {

namespace {

std::string tick_label(double value, double step) {
  char buffer[32];
  const int decimals = step >= 1.0 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

struct Axes {
  Rect frame;  // px
  double t0, t1, f0, f1;
  Point2 map(double t, double f) const {
    return {frame.x + (t - t0) / (t1 - t0) * frame.width, frame.bottom() - (f - f0) / (f1 - f0) * frame.height};
  }
};

std::vector<Point2> curve(const Axes& axes, const std::vector<ForceSample>& series, bool horizontal, double t_max) {
  std::vector<Point2> points;
  for (const ForceSample& s : series) {
    if (s.time_s > t_max) break;
    points.push_back(axes.map(std::clamp(s.time_s, axes.t0, axes.t1),
                              std::clamp(horizontal ? s.horizontal_N : s.vertical_N, axes.f0, axes.f1)));
  }
  return points;
}

}  // namespace

void draw_force_plot(OverlayPainter& painter, const FrameScene& scene, const Rect& area) {
  const Rgb ink = {0.1f, 0.1f, 0.1f}, grid = {0.85f, 0.85f, 0.85f};
  painter.fill_rect(area, {1.0f, 1.0f, 1.0f});
  const int text_px = std::clamp(int(area.height / 11.0), 9, 18);
  const double line_px = std::max(1.0, text_px / 7.0);

  // axis ranges: fixed by the scene, or the data's (the whole measured record, so it does not rescale)
  double t0 = 0.0, t1 = std::max(1.0, scene.time_s), f0 = 0.0, f1 = 1.0;
  auto widen = [&](const std::vector<ForceSample>& series) {
    for (const ForceSample& s : series) {
      t1 = std::max(t1, s.time_s);
      f0 = std::min({f0, s.horizontal_N, s.vertical_N});
      f1 = std::max({f1, s.horizontal_N, s.vertical_N});
    }
  };
  widen(scene.simulated_forces);
  widen(scene.measured_forces);
  if (scene.plot_time_range_s) t0 = (*scene.plot_time_range_s)[0], t1 = (*scene.plot_time_range_s)[1];
  if (scene.plot_force_range_N) f0 = (*scene.plot_force_range_N)[0], f1 = (*scene.plot_force_range_N)[1];
  const std::vector<double> f_ticks = nice_ticks(f0, f1, 4);
  if (!scene.plot_force_range_N && f_ticks.size() >= 2) {  // round the range out to whole ticks
    const double step = f_ticks[1] - f_ticks[0];
    f0 = std::floor(f0 / step + 1e-9) * step;
    f1 = std::ceil(f1 / step - 1e-9) * step;
  }

  // margins: tick labels and axis titles left and below, legend above
  const double left = 3.2 * text_px + painter.text_width(tick_label(f0, 1.0), text_px);
  const Axes axes{{area.x + left, area.y + 1.9 * text_px, area.width - left - 1.2 * text_px,
                   area.height - 4.6 * text_px},
                  t0, t1, f0, f1};
  const Rect& box = axes.frame;

  const std::vector<double> t_ticks = nice_ticks(t0, t1, 8);
  const std::vector<double> f_ticks_final = nice_ticks(f0, f1, 4);
  for (double t : t_ticks) {
    const Point2 p = axes.map(t, f0);
    painter.line({p.x, box.y}, {p.x, box.bottom()}, 1.0, grid);
    painter.line({p.x, box.bottom()}, {p.x, box.bottom() + 0.35 * text_px}, line_px, ink);
    painter.text(tick_label(t, t_ticks.size() > 1 ? t_ticks[1] - t_ticks[0] : 1.0), p.x,
                 box.bottom() + 1.4 * text_px, text_px, ink, Anchor::centre);
  }
  for (double f : f_ticks_final) {
    const Point2 p = axes.map(t0, f);
    painter.line({box.x, p.y}, {box.right(), p.y}, 1.0, grid);
    painter.line({box.x - 0.35 * text_px, p.y}, {box.x, p.y}, line_px, ink);
    painter.text(tick_label(f, f_ticks_final.size() > 1 ? f_ticks_final[1] - f_ticks_final[0] : 1.0),
                 box.x - 0.5 * text_px, p.y + 0.35 * text_px, text_px, ink, Anchor::right);
  }
  if (f0 < 0.0 && f1 > 0.0) painter.line(axes.map(t0, 0.0), axes.map(t1, 0.0), line_px, {0.5f, 0.5f, 0.5f});
  painter.rect_outline(box, line_px, ink);
  painter.text("time (s)", box.x + 0.5 * box.width, area.bottom() - 0.5 * text_px, text_px, ink, Anchor::centre);
  painter.vertical_text("force (N)", area.x + 0.8 * text_px, box.y + 0.5 * box.height, text_px, ink);

  const double curve_px = std::max(1.5, text_px / 6.0), dash_px = 2.5 * text_px / 3.0;
  painter.polyline(curve(axes, scene.measured_forces, true, t1), curve_px, kHorizontalForceColour, dash_px);
  painter.polyline(curve(axes, scene.measured_forces, false, t1), curve_px, kVerticalForceColour, dash_px);
  painter.polyline(curve(axes, scene.simulated_forces, true, scene.time_s), curve_px, kHorizontalForceColour);
  painter.polyline(curve(axes, scene.simulated_forces, false, scene.time_s), curve_px, kVerticalForceColour);
  // the current time
  if (scene.time_s >= t0 && scene.time_s <= t1)
    painter.line(axes.map(scene.time_s, f0), axes.map(scene.time_s, f1), 1.0, {0.4f, 0.4f, 0.4f});

  // legend in a row above the axes: solid = simulated, dashed = measured
  double x = box.x;
  const double y = area.y + 1.3 * text_px;
  auto entry = [&](const std::string& label, Rgb colour, double dash) {
    painter.polyline({{x, y - 0.35 * text_px}, {x + 2.2 * text_px, y - 0.35 * text_px}}, curve_px, colour, dash);
    x += 2.6 * text_px;
    x += painter.text(label, x, y, text_px, ink) + 1.2 * text_px;
  };
  entry("horizontal", kHorizontalForceColour, 0.0);
  entry("vertical", kVerticalForceColour, 0.0);
  if (!scene.measured_forces.empty()) {
    entry("measured horizontal", kHorizontalForceColour, 0.4 * text_px);
    entry("measured vertical", kVerticalForceColour, 0.4 * text_px);
  }
}

}  // namespace render
