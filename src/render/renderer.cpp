#include "render/renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <map>

#include "render/annotations.h"
#include "render/camera.h"
#include "render/colouring.h"
#include "render/font.h"
#include "render/force_plot.h"
#include "render/overlay_painter.h"
#include "render/png_io.h"
#include "render/scene_renderer.h"

namespace render {

namespace {

const float kBackground[3] = {0.98f, 0.98f, 0.97f};

// our own framebuffers, never the backend's default one: a multisampled one drawn into
// (edges and thin plot lines antialiased, so sub-pixel shifts change pixels by fractions
// rather than all-or-nothing) and a single-sampled one it resolves into for reading
class Framebuffer {
 public:
  ~Framebuffer() { release(); }
  void ensure(int width, int height, int samples) {
    if (width == width_ && height == height_ && samples == samples_) return;
    release();
    glGenFramebuffers(2, fbo_);
    glGenRenderbuffers(3, buffers_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, buffers_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, buffers_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers_[1]);
    check(width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_[1]);
    glBindRenderbuffer(GL_RENDERBUFFER, buffers_[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers_[2]);
    check(width, height);
    width_ = width;
    height_ = height;
    samples_ = samples;
  }
  void bind_for_drawing() const { glBindFramebuffer(GL_FRAMEBUFFER, fbo_[0]); }
  // resolves the samples and leaves the single-sampled buffer bound for glReadPixels
  void resolve() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_[1]);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_[1]);
  }

 private:
  static void check(int width, int height) {
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("framebuffer of " + std::to_string(width) + " x " + std::to_string(height) + " is incomplete");
  }
  void release() {
    if (fbo_[0]) glDeleteFramebuffers(2, fbo_);
    if (buffers_[0]) glDeleteRenderbuffers(3, buffers_);
    fbo_[0] = fbo_[1] = buffers_[0] = buffers_[1] = buffers_[2] = 0;
    width_ = height_ = samples_ = 0;
  }
  GLuint fbo_[2] = {0, 0}, buffers_[3] = {0, 0, 0};
  int width_ = 0, height_ = 0, samples_ = 0;
};

// where the 3-D view and the plot go (px, top left)
struct Layout {
  Rect view, plot;
};

Layout layout(const RenderSettings& s) {
  const double w = s.width_px, h = s.height_px, f = std::clamp(s.plot_fraction, 0.1, 0.6);
  switch (s.plot) {
    case PlotPlacement::bottom: return {{0, 0, w, std::round(h * (1 - f))}, {0, std::round(h * (1 - f)), w, h - std::round(h * (1 - f))}};
    case PlotPlacement::right: return {{0, 0, std::round(w * (1 - f)), h}, {std::round(w * (1 - f)), 0, w - std::round(w * (1 - f)), h}};
    case PlotPlacement::none: break;
  }
  return {{0, 0, w, h}, {}};
}

}  // namespace

struct Renderer::Impl {
  GlContext& context;
  Framebuffer framebuffer;
  SceneRenderer scene_renderer;
  std::map<std::string, std::unique_ptr<Font>> fonts;
  std::map<std::string, std::unique_ptr<OverlayPainter>> painters;

  explicit Impl(GlBackend backend) : context(shared_gl_context(backend)) {}

  OverlayPainter& painter(const std::string& font_path) {
    auto& p = painters[font_path];
    if (!p) {
      auto& f = fonts[font_path];
      f = std::make_unique<Font>(font_path);
      p = std::make_unique<OverlayPainter>(*f);
    }
    return *p;
  }
};

Renderer::Renderer(GlBackend backend) {
  shared_gl_context(backend);  // context first: Impl's members create GL objects
  impl_ = std::make_unique<Impl>(backend);
}

Renderer::~Renderer() = default;

GlInfo Renderer::gl_info() const { return current_gl_info(impl_->context); }

Image Renderer::render(const FrameScene& scene, const RenderSettings& settings) {
  if (settings.width_px < 2 || settings.height_px < 2 || settings.width_px > 16384 || settings.height_px > 16384)
    throw GlError("image size " + std::to_string(settings.width_px) + " x " + std::to_string(settings.height_px) +
                  " is out of range");
  OverlayPainter& painter = impl_->painter(settings.font_path);  // fails early if the font is missing
  impl_->framebuffer.ensure(settings.width_px, settings.height_px, std::clamp(settings.msaa_samples, 1, 8));
  impl_->framebuffer.bind_for_drawing();
  glViewport(0, 0, settings.width_px, settings.height_px);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const Layout l = layout(settings);
  SceneRenderer& sr = impl_->scene_renderer;
  const Bounds bounds = sr.scene_bounds(scene);
  const Bounds tool = scene.tools.empty() ? Bounds{} : sr.tool_bounds(scene, 0);
  const int view_w = int(l.view.width), view_h = int(l.view.height);
  const Camera camera = choose_camera(settings, bounds, tool, double(view_w) / view_h);
  const ViewMatrices matrices = view_matrices(camera, bounds, view_w, view_h);
  const ParticleColouring colouring = colour_particles(scene, settings);

  // GL's viewport origin is the bottom left
  glViewport(int(l.view.x), settings.height_px - int(l.view.bottom()), view_w, view_h);
  sr.draw(scene, settings, colouring, matrices, bounds);
  glViewport(0, 0, settings.width_px, settings.height_px);

  if (settings.time_stamp) draw_time_stamp(painter, scene.time_s, l.view);
  // a perspective view has no one scale: no bar
  if (settings.scale_bar && camera.orthographic) draw_scale_bar(painter, matrices.pixels_per_metre_at_target, l.view);
  if (settings.legend) draw_legend(painter, colouring, scene, settings, l.view);
  if (settings.plot != PlotPlacement::none) draw_force_plot(painter, scene, l.plot);
  painter.flush(settings.width_px, settings.height_px);

  impl_->framebuffer.resolve();
  Image image(settings.width_px, settings.height_px);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, settings.width_px, settings.height_px, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw GlError("OpenGL error " + std::to_string(error) + " while rendering");
  return image;
}

Renderer& shared_renderer(GlBackend backend) {
  static Renderer renderer(backend);
  return renderer;
}

void render_png(const FrameScene& scene, const RenderSettings& settings, const std::string& path) {
  write_png(shared_renderer(settings.backend).render(scene, settings), path);
}

std::string describe_gl(Renderer& renderer) {
  const GlInfo info = renderer.gl_info();
  return "GL backend:  " + info.backend + "\nGL vendor:   " + info.vendor + "\nGL renderer: " + info.renderer +
         "\nGL version:  " + info.version + "\n";
}

}  // namespace render
