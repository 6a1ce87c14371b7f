// GLSL programs built from the files in shaders/ (embedded at build time).
// A compile or link error names the shader file and line.
#pragma once

#include <glad/gl.h>

#include <stdexcept>
#include <string>

namespace render {

struct ShaderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// source of an embedded shader by file name ("particles.vert"); throws ShaderError if unknown
const char* shader_source(const std::string& file_name);

// "0:12(5): error: ..." (Mesa) or "ERROR: 0:12: ..." -> "shaders/FILE:12: (5): error: ..."
std::string name_shader_log(const std::string& file_name, const std::string& log);

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // compiles and links shaders/<vertex_file> and shaders/<fragment_file>
  ShaderProgram(const std::string& vertex_file, const std::string& fragment_file);
  // the same from explicit sources (tests); file names only label the errors
  static ShaderProgram from_sources(const std::string& vertex_file, const char* vertex_source,
                                    const std::string& fragment_file, const char* fragment_source);
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace render
