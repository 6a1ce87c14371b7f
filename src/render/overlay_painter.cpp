#include "render/overlay_painter.h"

#include <cmath>
#include <cstddef>

namespace render {

OverlayPainter::OverlayPainter(Font& font) : font_(font), program_("overlay.vert", "overlay.frag") {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const GLsizei stride = sizeof(Vertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, r)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, u)));
  glBindVertexArray(0);
}

OverlayPainter::~OverlayPainter() {
  for (auto& [size, texture] : atlas_textures_) glDeleteTextures(1, &texture);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void OverlayPainter::fill_triangle(Point2 a, Point2 b, Point2 c, Rgb colour, float alpha) {
  for (const Point2& p : {a, b, c})
    solids_.push_back({float(p.x), float(p.y), colour[0], colour[1], colour[2], alpha, -1.0f, -1.0f});
}

void OverlayPainter::fill_rect(const Rect& r, Rgb colour, float alpha) {
  const Point2 a{r.x, r.y}, b{r.right(), r.y}, c{r.right(), r.bottom()}, d{r.x, r.bottom()};
  fill_triangle(a, b, c, colour, alpha);
  fill_triangle(a, c, d, colour, alpha);
}

void OverlayPainter::segment(Point2 a, Point2 b, double width_px, Rgb colour) {
  const double dx = b.x - a.x, dy = b.y - a.y, length = std::hypot(dx, dy);
  if (length <= 0.0) return;
  // a quad around the segment, extended by half a width at both ends so joints close
  const double h = 0.5 * width_px, ux = dx / length * h, uy = dy / length * h;
  const Point2 p0{a.x - ux - uy, a.y - uy + ux}, p1{a.x - ux + uy, a.y - uy - ux};
  const Point2 p2{b.x + ux + uy, b.y + uy - ux}, p3{b.x + ux - uy, b.y + uy + ux};
  fill_triangle(p0, p1, p2, colour);
  fill_triangle(p0, p2, p3, colour);
}

void OverlayPainter::polyline(const std::vector<Point2>& points, double width_px, Rgb colour, double dash_px) {
  if (dash_px <= 0.0) {
    for (std::size_t i = 1; i < points.size(); ++i) segment(points[i - 1], points[i], width_px, colour);
    return;
  }
  // walk the arc: "on" for dash_px, "off" for dash_px, carried across vertices
  double phase = 0.0;  // arc length into the current dash period
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Point2 a = points[i - 1], b = points[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    double s = 0.0;
    while (s < length) {
      const bool on = phase < dash_px;
      const double step = std::min(length - s, (on ? dash_px : 2.0 * dash_px) - phase);
      if (on) {
        const double t0 = s / length, t1 = (s + step) / length;
        segment({a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y)}, {a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y)},
                width_px, colour);
      }
      s += step;
      phase = std::fmod(phase + step, 2.0 * dash_px);
    }
  }
}

void OverlayPainter::rect_outline(const Rect& r, double width_px, Rgb colour) {
  polyline({{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}, {r.x, r.y}}, width_px, colour);
}

void OverlayPainter::glyph_quad(std::vector<Vertex>& out, const GlyphAtlas& atlas, const Glyph& g, Point2 o,
                                bool rotated, Rgb colour) {
  if (g.width == 0 || g.height == 0) return;
  const float u0 = float(g.atlas_x) / atlas.width, v0 = float(g.atlas_y) / atlas.height;
  const float u1 = float(g.atlas_x + g.width) / atlas.width, v1 = float(g.atlas_y + g.height) / atlas.height;
  // corners of the bitmap: (left,top) (right,top) (right,bottom) (left,bottom)
  Point2 c[4];
  if (!rotated) {
    const double x0 = std::round(o.x) + g.bearing_x, y0 = std::round(o.y) - g.bearing_y;
    c[0] = {x0, y0}, c[1] = {x0 + g.width, y0}, c[2] = {x0 + g.width, y0 + g.height}, c[3] = {x0, y0 + g.height};
  } else {
    // pen runs upwards (-y); glyph "up" points to -x
    const double x0 = std::round(o.x) - g.bearing_y, y0 = std::round(o.y) - g.bearing_x;
    c[0] = {x0, y0}, c[1] = {x0, y0 - g.width}, c[2] = {x0 + g.height, y0 - g.width}, c[3] = {x0 + g.height, y0};
  }
  const float uv[4][2] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  for (int k : {0, 1, 2, 0, 2, 3})
    out.push_back({float(c[k].x), float(c[k].y), colour[0], colour[1], colour[2], 1.0f, uv[k][0], uv[k][1]});
}

double OverlayPainter::text(const std::string& s, double x, double baseline_y, int pixel_size, Rgb colour,
                            Anchor anchor) {
  const GlyphAtlas& atlas = font_.atlas(pixel_size);
  const double width = atlas.text_width(s);
  double pen = anchor == Anchor::left ? x : anchor == Anchor::centre ? x - 0.5 * width : x - width;
  auto& out = glyphs_by_size_[pixel_size];
  for (unsigned char ch : s) {
    const Glyph& g = atlas.glyphs[ch < 128 ? ch : '?'];
    glyph_quad(out, atlas, g, {pen, baseline_y}, false, colour);
    pen += g.advance;
  }
  return width;
}

void OverlayPainter::vertical_text(const std::string& s, double x, double y, int pixel_size, Rgb colour) {
  const GlyphAtlas& atlas = font_.atlas(pixel_size);
  // baseline at the right of the centre line so the glyphs' middle lands on x
  double pen = y + 0.5 * atlas.text_width(s);
  const double baseline_x = x + 0.35 * pixel_size;
  auto& out = glyphs_by_size_[pixel_size];
  for (unsigned char ch : s) {
    const Glyph& g = atlas.glyphs[ch < 128 ? ch : '?'];
    glyph_quad(out, atlas, g, {baseline_x, pen}, true, colour);
    pen -= g.advance;
  }
}

void OverlayPainter::flush(int image_width_px, int image_height_px) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  program_.use();
  glUniform2f(program_.uniform("image_size_px"), float(image_width_px), float(image_height_px));
  glUniform1i(program_.uniform("glyph_atlas"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  auto draw = [&](const std::vector<Vertex>& vertices) {
    if (vertices.empty()) return;
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
  };
  draw(solids_);
  for (auto& [size, vertices] : glyphs_by_size_) {
    GLuint& texture = atlas_textures_[size];
    if (!texture) {
      const GlyphAtlas& atlas = font_.atlas(size);
      glGenTextures(1, &texture);
      glBindTexture(GL_TEXTURE_2D, texture);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width, atlas.height, 0, GL_RED, GL_UNSIGNED_BYTE,
                   atlas.coverage.data());
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glBindTexture(GL_TEXTURE_2D, texture);
    draw(vertices);
  }
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  solids_.clear();
  glyphs_by_size_.clear();
}

}  // namespace render
