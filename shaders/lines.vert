#version 330 core
// World-space line segments (plate outlines).
layout(location = 0) in vec3 world_position;  // m
uniform mat4 view_projection;
uniform vec4 clip_plane;  // the cutaway of solid.vert
void main() {
  gl_ClipDistance[0] = dot(clip_plane, vec4(world_position, 1.0));
  gl_Position = view_projection * vec4(world_position, 1.0);
}
