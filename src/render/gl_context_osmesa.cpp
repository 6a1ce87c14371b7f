// OSMesa backend: Mesa's software off-screen context (llvmpipe). Gone in Mesa 25.1.
#include <GL/osmesa.h>  // declarations and constants only; the library is dlopen'ed
#include <dlfcn.h>

#include <string>
#include <vector>

#include "render/gl_context.h"

namespace render {

namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
      if ((library_ = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!library_) throw GlError("OSMesa: cannot load libOSMesa (install libosmesa6)");
    create_ = symbol<decltype(&OSMesaCreateContextAttribs)>("OSMesaCreateContextAttribs");
    make_current_ = symbol<decltype(&OSMesaMakeCurrent)>("OSMesaMakeCurrent");
    destroy_ = symbol<decltype(&OSMesaDestroyContext)>("OSMesaDestroyContext");
    get_proc_ = symbol<decltype(&OSMesaGetProcAddress)>("OSMesaGetProcAddress");

    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = create_(attributes, nullptr);
    if (!context_) throw GlError("OSMesa: OSMesaCreateContextAttribs refused a 3.3 core profile context");
    // the default framebuffer is never drawn to (we render into our own FBO): 1 x 1 is enough
    if (!make_current_(context_, dummy_pixels_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw GlError("OSMesa: OSMesaMakeCurrent failed");
  }

  ~OsmesaContext() override {
    if (context_) destroy_(context_);
    // the library stays loaded: Mesa registers atexit handlers that would dangle otherwise
  }

  void* proc_address(const char* name) const override { return reinterpret_cast<void*>(get_proc_(name)); }
  GlBackend backend() const override { return GlBackend::osmesa; }

 private:
  template <class Function>
  Function symbol(const char* name) {
    void* address = dlsym(library_, name);
    if (!address) throw GlError(std::string("OSMesa: libOSMesa lacks ") + name);
    return reinterpret_cast<Function>(address);
  }

  void* library_ = nullptr;
  decltype(&OSMesaCreateContextAttribs) create_ = nullptr;
  decltype(&OSMesaMakeCurrent) make_current_ = nullptr;
  decltype(&OSMesaDestroyContext) destroy_ = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_ = nullptr;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> dummy_pixels_ = std::vector<unsigned char>(4);
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace render
