// An off-screen OpenGL 3.3+ core context behind a small interface, so the renderer
// does not care whether Mesa's OSMesa or EGL (surfaceless platform) provides it.
// Each backend's library is dlopen'ed, never linked: libOSMesa and libGL both export
// the gl* symbols and must not meet in one binary. All drawing goes to our own FBO,
// so the backend only has to make a context current.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace render {

struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class GlBackend { automatic, osmesa, egl };

// "osmesa", "egl", "auto" -> backend; throws GlError on anything else
GlBackend parse_gl_backend(const std::string& name);
const char* gl_backend_name(GlBackend backend);

class GlContext {
 public:
  virtual ~GlContext() = default;
  // address of a GL function (core or extension) for the glad loader
  virtual void* proc_address(const char* name) const = 0;
  virtual GlBackend backend() const = 0;
};

// automatic: $BUCKETDEM_GL (osmesa|egl) if set, else OSMesa, else EGL.
// Makes the context current and loads the GL functions; throws GlError naming what failed.
std::unique_ptr<GlContext> create_gl_context(GlBackend requested = GlBackend::automatic);

struct GlInfo {
  std::string backend;   // "osmesa" or "egl"
  std::string vendor;    // GL_VENDOR
  std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
};

// strings of the current context (what `--verbose` prints)
GlInfo current_gl_info(const GlContext& context);

// the renderer's one process-wide context, created on first use (GL work is single-threaded here)
GlContext& shared_gl_context(GlBackend requested = GlBackend::automatic);

// backends (gl_context_osmesa.cpp, gl_context_egl.cpp); they throw GlError if unavailable
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_egl_context();

}  // namespace render
