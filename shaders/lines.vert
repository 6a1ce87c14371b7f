#version 330 core
// World-space line segments (plate outlines).
layout(location = 0) in vec3 world_position;  // m
uniform mat4 view_projection;
void main() { gl_Position = view_projection * vec4(world_position, 1.0); }
