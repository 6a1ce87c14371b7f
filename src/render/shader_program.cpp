#include "render/shader_program.h"

#include <regex>
#include <sstream>
#include <utility>

#include "render/embedded_shaders.h"

namespace render {

namespace {

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(length > 0 ? length : 1), '\0');
  if (is_program) glGetProgramInfoLog(object, length, nullptr, log.data());
  else glGetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compile(GLenum stage, const std::string& file_name, const char* source) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(shader, false);
    glDeleteShader(shader);
    throw ShaderError("GLSL compile error:\n" + name_shader_log(file_name, log));
  }
  return shader;
}

}  // namespace

const char* shader_source(const std::string& file_name) {
  for (int i = 0; i < kEmbeddedShaderCount; ++i)
    if (file_name == kEmbeddedShaders[i].file_name) return kEmbeddedShaders[i].source;
  throw ShaderError("no shader shaders/" + file_name + " was embedded at build time");
}

std::string name_shader_log(const std::string& file_name, const std::string& log) {
  // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error ..."; others: "ERROR: 0:12: ..."
  static const std::regex mesa(R"(^\s*\d+:(\d+)\((\d+)\):\s*(.*)$)");
  static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(.*)$)");
  static const std::regex generic(R"(^\s*(ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$)");
  std::istringstream lines(log);
  std::string line, out;
  std::smatch m;
  while (std::getline(lines, line)) {
    if (std::regex_match(line, m, mesa))
      out += "shaders/" + file_name + ":" + m[1].str() + ":" + m[2].str() + ": " + m[3].str();
    else if (std::regex_match(line, m, nvidia))
      out += "shaders/" + file_name + ":" + m[1].str() + ": " + m[2].str();
    else if (std::regex_match(line, m, generic))
      out += "shaders/" + file_name + ":" + m[2].str() + ": " + m[1].str() + ": " + m[3].str();
    else
      out += "shaders/" + file_name + ": " + line;
    out += '\n';
  }
  return out;
}

ShaderProgram::ShaderProgram(const std::string& vertex_file, const std::string& fragment_file)
    : ShaderProgram(from_sources(vertex_file, shader_source(vertex_file), fragment_file, shader_source(fragment_file))) {}

ShaderProgram ShaderProgram::from_sources(const std::string& vertex_file, const char* vertex_source,
                                          const std::string& fragment_file, const char* fragment_source) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_file, vertex_source);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, fragment_file, fragment_source);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  ShaderProgram program;
  program.id_ = glCreateProgram();
  glAttachShader(program.id_, vertex);
  glAttachShader(program.id_, fragment);
  glLinkProgram(program.id_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id_, GL_LINK_STATUS, &ok);
  if (!ok)
    throw ShaderError("GLSL link error in shaders/" + vertex_file + " + shaders/" + fragment_file + ":\n" +
                      info_log(program.id_, true));
  return program;
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : id_(std::exchange(other.id_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteProgram(id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

}  // namespace render
