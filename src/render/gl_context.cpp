// Backend choice, glad loading and the GL strings.
#include "render/gl_context.h"

#include <glad/gl.h>

#include <cstdlib>
#include <string>

namespace render {

namespace {

const GlContext* g_loading_context = nullptr;  // glad's loader takes no user pointer

GLADapiproc load_proc(const char* name) {
  return reinterpret_cast<GLADapiproc>(g_loading_context->proc_address(name));
}

void load_gl_functions(const GlContext& context) {
  g_loading_context = &context;
  const int version = gladLoadGL(load_proc);
  g_loading_context = nullptr;
  if (version == 0) throw GlError("could not load the OpenGL functions through glad");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
    throw GlError("OpenGL 3.3 core is needed, the context offers " + std::to_string(GLAD_VERSION_MAJOR(version)) +
                  "." + std::to_string(GLAD_VERSION_MINOR(version)));
}

std::string gl_string(GLenum which) {
  const GLubyte* s = glGetString(which);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace

GlBackend parse_gl_backend(const std::string& name) {
  if (name == "osmesa") return GlBackend::osmesa;
  if (name == "egl") return GlBackend::egl;
  if (name == "auto" || name.empty()) return GlBackend::automatic;
  throw GlError("unknown GL backend '" + name + "' (expected osmesa, egl or auto)");
}

const char* gl_backend_name(GlBackend backend) {
  switch (backend) {
    case GlBackend::osmesa: return "osmesa";
    case GlBackend::egl: return "egl";
    case GlBackend::automatic: break;
  }
  return "auto";
}

std::unique_ptr<GlContext> create_gl_context(GlBackend requested) {
  if (requested == GlBackend::automatic) {
    if (const char* env = std::getenv("BUCKETDEM_GL")) requested = parse_gl_backend(env);
  }
  std::unique_ptr<GlContext> context;
  if (requested == GlBackend::osmesa) {
    context = create_osmesa_context();
  } else if (requested == GlBackend::egl) {
    context = create_egl_context();
  } else {
    // OSMesa first: it needs nothing but Mesa; EGL for Mesa >= 25.1, where OSMesa is gone
    try {
      context = create_osmesa_context();
    } catch (const GlError& osmesa_error) {
      try {
        context = create_egl_context();
      } catch (const GlError& egl_error) {
        throw GlError(std::string("no OpenGL context: ") + osmesa_error.what() + "; " + egl_error.what());
      }
    }
  }
  load_gl_functions(*context);
  return context;
}

GlInfo current_gl_info(const GlContext& context) {
  return {gl_backend_name(context.backend()), gl_string(GL_VENDOR), gl_string(GL_RENDERER), gl_string(GL_VERSION)};
}

GlContext& shared_gl_context(GlBackend requested) {
  static std::unique_ptr<GlContext> context = create_gl_context(requested);
  return *context;
}

}  // namespace render
