// EGL backend on the Mesa surfaceless platform: no window system, no surface; llvmpipe
// here, the hardware device where there is one.
#include <EGL/egl.h>  // declarations and constants only; libEGL is dlopen'ed
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstring>
#include <string>

#include "render/gl_context.h"

namespace render {

namespace {

class EglContext final : public GlContext {
 public:
  EglContext() {
    library_ = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!library_) throw GlError("EGL: cannot load libEGL.so.1 (install libegl1)");
    get_proc_ = symbol<decltype(&eglGetProcAddress)>("eglGetProcAddress");
    auto query_string = symbol<decltype(&eglQueryString)>("eglQueryString");
    auto initialize = symbol<decltype(&eglInitialize)>("eglInitialize");
    auto bind_api = symbol<decltype(&eglBindAPI)>("eglBindAPI");
    auto choose_config = symbol<decltype(&eglChooseConfig)>("eglChooseConfig");
    auto create_context = symbol<decltype(&eglCreateContext)>("eglCreateContext");
    auto make_current = symbol<decltype(&eglMakeCurrent)>("eglMakeCurrent");
    terminate_ = symbol<decltype(&eglTerminate)>("eglTerminate");
    destroy_context_ = symbol<decltype(&eglDestroyContext)>("eglDestroyContext");

    const char* client_extensions = query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client_extensions || !std::strstr(client_extensions, "EGL_MESA_platform_surfaceless"))
      throw GlError("EGL: EGL_MESA_platform_surfaceless is not offered");
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc_("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) throw GlError("EGL: no eglGetPlatformDisplayEXT");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !initialize(display_, &major, &minor))
      throw GlError("EGL: cannot initialise the surfaceless display");
    if (!bind_api(EGL_OPENGL_API)) throw GlError("EGL: desktop OpenGL is not available");

    // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which the surfaceless platform has none of
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!choose_config(display_, config_attributes, &config, 1, &count) || count == 0)
      throw GlError("EGL: no OpenGL config on the surfaceless display");
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = create_context(display_, config, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) throw GlError("EGL: eglCreateContext refused a 3.3 core profile context");
    if (!make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw GlError("EGL: cannot make the context current without a surface");
  }

  ~EglContext() override {
    if (context_ != EGL_NO_CONTEXT) destroy_context_(display_, context_);
    if (display_ != EGL_NO_DISPLAY) terminate_(display_);
  }

  // Mesa offers EGL_KHR_get_all_proc_addresses: core functions come through here too
  void* proc_address(const char* name) const override { return reinterpret_cast<void*>(get_proc_(name)); }
  GlBackend backend() const override { return GlBackend::egl; }

 private:
  template <class Function>
  Function symbol(const char* name) {
    void* address = dlsym(library_, name);
    if (!address) throw GlError(std::string("EGL: libEGL lacks ") + name);
    return reinterpret_cast<Function>(address);
  }

  void* library_ = nullptr;
  decltype(&eglGetProcAddress) get_proc_ = nullptr;
  decltype(&eglTerminate) terminate_ = nullptr;
  decltype(&eglDestroyContext) destroy_context_ = nullptr;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace render
