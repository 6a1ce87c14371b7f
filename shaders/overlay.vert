#version 330 core
// 2-D overlay (plot, text, legend, scale bar) in pixels, origin at the top left.
layout(location = 0) in vec2 pixel_position;
layout(location = 1) in vec4 vertex_colour;
layout(location = 2) in vec2 glyph_uv;  // < 0: solid fill
uniform vec2 image_size_px;
out vec4 colour;
out vec2 uv;
void main() {
  colour = vertex_colour;
  uv = glyph_uv;
  vec2 ndc = pixel_position / image_size_px * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
