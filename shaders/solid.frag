#version 330 core
// Flat shading: ambient sky/ground term plus one directional light, shadowed by a
// depth map (2 x 2 percentage-closer filter).
flat in vec3 world_normal;
flat in vec3 colour;
in vec4 light_space_position;

uniform vec3 towards_light;       // unit vector
uniform sampler2DShadow shadow_map;
uniform bool use_shadows;
uniform float shadow_texel;       // 1 / shadow map size
uniform float alpha;

out vec4 frag_colour;

float lit_fraction() {
  if (!use_shadows) return 1.0;
  vec3 p = light_space_position.xyz / light_space_position.w * 0.5 + 0.5;
  if (p.z > 1.0) return 1.0;
  float bias = 0.0015;
  float sum = 0.0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      sum += texture(shadow_map, vec3(p.xy + (vec2(i, j) - 0.5) * shadow_texel, p.z - bias));
  return 0.25 * sum;
}

void main() {
  vec3 n = normalize(world_normal);
  if (!gl_FrontFacing) n = -n;  // open meshes (plates) are seen from both sides
  float diffuse = max(dot(n, towards_light), 0.0) * lit_fraction();
  float sky = 0.5 + 0.5 * n.z;    // hemisphere ambient: faces up are brighter
  vec3 shade = colour * (0.30 + 0.15 * sky + 0.62 * diffuse);
  frag_colour = vec4(shade, alpha);
}
