#version 330 core
// Solids (particles, tools, plates, floor), instanced: the mesh in its body frame,
// placed by a per-instance position, orientation quaternion (x, y, z, w) and scale.
layout(location = 0) in vec3 body_position;   // m
layout(location = 1) in vec3 body_normal;
layout(location = 2) in vec3 instance_position;  // m
layout(location = 3) in vec4 instance_orientation;
layout(location = 4) in float instance_scale;
layout(location = 5) in vec3 instance_colour;

uniform mat4 view_projection;
uniform mat4 light_view_projection;
uniform vec4 clip_plane;  // cutaway: drawn where dot(clip_plane, world) >= 0; (0, 0, 0, 1) keeps all

flat out vec3 world_normal;
flat out vec3 colour;
out vec4 light_space_position;

vec3 rotate(vec4 q, vec3 v) {
  vec3 t = 2.0 * cross(q.xyz, v);
  return v + q.w * t + cross(q.xyz, t);
}

void main() {
  vec3 world = instance_position + rotate(instance_orientation, instance_scale * body_position);
  world_normal = rotate(instance_orientation, body_normal);
  colour = instance_colour;
  light_space_position = light_view_projection * vec4(world, 1.0);
  gl_ClipDistance[0] = dot(clip_plane, vec4(world, 1.0));
  gl_Position = view_projection * vec4(world, 1.0);
}
