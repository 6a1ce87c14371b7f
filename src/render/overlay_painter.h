// 2-D drawing on top of the 3-D view, in pixels with the origin at the top left:
// filled rectangles, thick (optionally dashed) polylines and text. Geometry is
// collected on the CPU and drawn in one pass by flush() (core profile has no wide lines).
#pragma once

#include <glad/gl.h>

#include <map>
#include <string>
#include <vector>

#include "render/font.h"
#include "render/frame.h"
#include "render/shader_program.h"

namespace render {

struct Point2 {
  double x = 0.0, y = 0.0;  // px
};

struct Rect {
  double x = 0.0, y = 0.0, width = 0.0, height = 0.0;  // px, top left
  double right() const { return x + width; }
  double bottom() const { return y + height; }
};

enum class Anchor { left, centre, right };

class OverlayPainter {
 public:
  explicit OverlayPainter(Font& font);
  ~OverlayPainter();
  OverlayPainter(const OverlayPainter&) = delete;
  OverlayPainter& operator=(const OverlayPainter&) = delete;

  void fill_rect(const Rect& r, Rgb colour, float alpha = 1.0f);
  void fill_triangle(Point2 a, Point2 b, Point2 c, Rgb colour, float alpha = 1.0f);
  // dash_px > 0: dashes and gaps of that length along the arc
  void polyline(const std::vector<Point2>& points, double width_px, Rgb colour, double dash_px = 0.0);
  void line(Point2 a, Point2 b, double width_px, Rgb colour) { polyline({a, b}, width_px, colour); }
  void rect_outline(const Rect& r, double width_px, Rgb colour);
  // baseline_y: the text's baseline; returns the drawn width (px)
  double text(const std::string& s, double x, double baseline_y, int pixel_size, Rgb colour,
              Anchor anchor = Anchor::left);
  // text turned 90 degrees counter-clockwise (y-axis labels), centred on (x, y)
  void vertical_text(const std::string& s, double x, double y, int pixel_size, Rgb colour);
  double text_width(const std::string& s, int pixel_size) { return font_.atlas(pixel_size).text_width(s); }

  // draws everything collected into the bound framebuffer, then clears the lists
  void flush(int image_width_px, int image_height_px);

 private:
  struct Vertex {
    float x, y, r, g, b, a, u, v;
  };
  void segment(Point2 a, Point2 b, double width_px, Rgb colour);
  void glyph_quad(std::vector<Vertex>& out, const GlyphAtlas& atlas, const Glyph& g, Point2 origin, bool rotated,
                  Rgb colour);

  Font& font_;
  ShaderProgram program_;
  GLuint vao_ = 0, vbo_ = 0;
  std::vector<Vertex> solids_;
  std::map<int, std::vector<Vertex>> glyphs_by_size_;
  std::map<int, GLuint> atlas_textures_;
};

}  // namespace render
