#include <gtest/gtest.h>

#include "render/shader_program.h"
#include "render_test_support.h"

TEST(ShaderProgram, CompileErrorNamesTheFileAndLine) {
  render_test::renderer();  // a current context
  const char* vertex = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
  const char* broken = "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(undeclared_thing);\n}\n";
  try {
    render::ShaderProgram::from_sources("ok.vert", vertex, "broken.frag", broken);
    FAIL() << "a broken shader compiled";
  } catch (const render::ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("shaders/broken.frag:4:"), std::string::npos) << e.what();
  }
}

TEST(ShaderProgram, EveryEmbeddedShaderBuilds) {
  render_test::renderer();
  EXPECT_NO_THROW(render::ShaderProgram("solid.vert", "solid.frag"));
  EXPECT_NO_THROW(render::ShaderProgram("shadow.vert", "shadow.frag"));
  EXPECT_NO_THROW(render::ShaderProgram("lines.vert", "lines.frag"));
  EXPECT_NO_THROW(render::ShaderProgram("overlay.vert", "overlay.frag"));
  EXPECT_THROW(render::shader_source("missing.frag"), render::ShaderError);
}

TEST(ShaderProgram, LogLinesAreRenamed) {
  EXPECT_EQ(render::name_shader_log("a.frag", "0:12(5): error: syntax error"), "shaders/a.frag:12:5: error: syntax error\n");
}
