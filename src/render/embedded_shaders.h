// The GLSL files of shaders/, compiled into the library by embed_shaders.cmake.
#pragma once

namespace render {

struct EmbeddedShader {
  const char* file_name;  // e.g. "particles.vert"
  const char* source;
};

extern const EmbeddedShader kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;

}  // namespace render
