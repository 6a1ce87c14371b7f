#version 330 core
// Depth from the light: the same placement as solid.vert, no shading.
layout(location = 0) in vec3 body_position;
layout(location = 2) in vec3 instance_position;
layout(location = 3) in vec4 instance_orientation;
layout(location = 4) in float instance_scale;

uniform mat4 light_view_projection;
uniform vec4 clip_plane;  // the cutaway of solid.vert: what is cut away casts no shadow

vec3 rotate(vec4 q, vec3 v) {
  vec3 t = 2.0 * cross(q.xyz, v);
  return v + q.w * t + cross(q.xyz, t);
}

void main() {
  vec3 world = instance_position + rotate(instance_orientation, instance_scale * body_position);
  gl_ClipDistance[0] = dot(clip_plane, vec4(world, 1.0));
  gl_Position = light_view_projection * vec4(world, 1.0);
}
