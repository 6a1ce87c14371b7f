// The renderer's public face: FrameScene + RenderSettings -> Image, PNG or video frame.
//
//   render::Renderer renderer;                     // GL context on first use (OSMesa, else EGL)
//   render::Image image = renderer.render(scene, settings);
//   render::render_png(scene, settings, "out.png");
#pragma once

#include <memory>
#include <string>

#include "render/frame.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/render_settings.h"

namespace render {

class Renderer {
 public:
  // creates (or joins) the process's GL context; throws GlError if there is none
  explicit Renderer(GlBackend backend = GlBackend::automatic);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // deterministic: the same scene and settings give the same pixels on the same Mesa
  Image render(const FrameScene& scene, const RenderSettings& settings);

  GlInfo gl_info() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// one frame to a PNG file, through a renderer kept for the process (GL resources reused)
void render_png(const FrameScene& scene, const RenderSettings& settings, const std::string& path);

// the process renderer render_png uses (created on first call)
Renderer& shared_renderer(GlBackend backend = GlBackend::automatic);

// GL backend, vendor, renderer and version, one per line (for --verbose)
std::string describe_gl(Renderer& renderer);

}  // namespace render
