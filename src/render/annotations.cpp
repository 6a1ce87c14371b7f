#include "render/annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace render {

namespace {

const Rgb kInk = {0.08f, 0.08f, 0.08f};

int text_size(const Rect& view) { return std::clamp(int(view.height / 24.0), 9, 28); }

}  // namespace

std::string time_stamp_text(double time_s) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "T = %.1f s", time_s);
  return buffer;
}

void draw_time_stamp(OverlayPainter& painter, double time_s, const Rect& view) {
  const int px = int(text_size(view) * 1.3);
  painter.text(time_stamp_text(time_s), view.x + 0.6 * px, view.y + 1.3 * px, px, kInk);
}

double scale_bar_length_m(double view_width_m) {
  if (!(view_width_m > 0.0) || !std::isfinite(view_width_m)) return 0.0;
  const double most_m = 0.15 * view_width_m;
  const double decade_m = std::pow(10.0, std::floor(std::log10(most_m)));
  for (double m : {5.0, 2.0})
    if (m * decade_m <= most_m * (1.0 + 1e-9)) return m * decade_m;
  return decade_m;
}

std::string scale_bar_label(double length_m) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g m", length_m);
  return buffer;
}

void draw_scale_bar(OverlayPainter& painter, double pixels_per_metre, const Rect& view) {
  const int px = text_size(view);
  const double length_m = scale_bar_length_m(view.width / pixels_per_metre);
  const double length = length_m * pixels_per_metre;
  if (!(length > 4.0)) return;
  // on the time stamp's line, after the widest stamp (so it does not move as T grows): the
  // top margin, air in every view, where below it the whole-bin view has the bin's top edge
  // and the bottom left of a close view is the floor's front edge
  const int stamp_px = int(px * 1.3);
  const double thick = std::max(2.0, px / 5.0);
  const double x = view.x + 0.6 * stamp_px + painter.text_width(time_stamp_text(-88.8), stamp_px) + 1.2 * px;
  const double y = view.y + 1.3 * stamp_px;  // the bar's lower edge, on the stamp's baseline
  painter.fill_rect({x, y - thick, length, thick}, kInk);
  painter.fill_rect({x, y - 3.0 * thick, thick, 3.0 * thick}, kInk);
  painter.fill_rect({x + length - thick, y - 3.0 * thick, thick, 3.0 * thick}, kInk);
  painter.text(scale_bar_label(length_m), x + length + 0.5 * px, y, px, kInk);
}

void draw_legend(OverlayPainter& painter, const ParticleColouring& colouring, const FrameScene& scene,
                 const RenderSettings& settings, const Rect& view) {
  const int px = text_size(view);
  if (colouring.encodes_value) {
    // vertical colour bar with the range's ends and middle labelled
    const double bar_h = std::min(view.height * 0.45, 12.0 * px), bar_w = 0.9 * px;
    const double x = view.right() - 5.5 * px, y = view.y + 2.2 * px;
    const int steps = 64;
    for (int i = 0; i < steps; ++i) {
      const double t = (i + 0.5) / steps;
      painter.fill_rect({x, y + bar_h * (1.0 - double(i + 1) / steps), bar_w, bar_h / steps + 0.5}, colour_map(t));
    }
    painter.rect_outline({x, y, bar_w, bar_h}, 1.0, kInk);
    for (double t : {0.0, 0.5, 1.0}) {
      char label[32];
      const double v = colouring.range[0] + t * (colouring.range[1] - colouring.range[0]);
      std::snprintf(label, sizeof label, "%.2f", v);
      painter.text(label, x + bar_w + 0.3 * px, y + bar_h * (1.0 - t) + 0.35 * px, px, kInk);
    }
    painter.text(colouring.quantity, x + 0.5 * bar_w, y - 0.6 * px, px, kInk, Anchor::centre);
    return;
  }
  if (settings.colour_by != ColourBy::shape || scene.prototypes.empty()) return;
  // swatches of the shapes, one line each
  double width = 0.0;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scene.prototypes.size(); ++i) {
    names.push_back(i < scene.prototype_names.size() ? scene.prototype_names[i] : "shape " + std::to_string(i));
    width = std::max(width, painter.text_width(names.back(), px));
  }
  const double x = view.right() - width - 2.6 * px, line = 1.35 * px;
  double y = view.y + 1.6 * px;
  for (std::size_t i = 0; i < names.size(); ++i, y += line) {
    painter.fill_rect({x, y - 0.8 * px, 0.9 * px, 0.9 * px}, shape_colour(int(i)));
    painter.text(names[i], x + 1.4 * px, y, px, kInk);
  }
}

}  // namespace render
