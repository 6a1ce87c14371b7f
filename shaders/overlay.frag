#version 330 core
uniform sampler2D glyph_atlas;  // coverage in the red channel
in vec4 colour;
in vec2 uv;
out vec4 frag_colour;
void main() {
  float coverage = uv.x < 0.0 ? 1.0 : texture(glyph_atlas, uv).r;
  frag_colour = vec4(colour.rgb, colour.a * coverage);
}
