// The GL context: a 3.3+ core profile from whichever backend BUCKETDEM_GL names
// (this file also runs as ctest render_tests_egl_backend with BUCKETDEM_GL=egl).
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/gl_context.h"
#include "render/renderer.h"
#include "render_test_support.h"

TEST(GlContext, GivesCoreProfileFromTheRequestedBackend) {
  const render::GlInfo info = render_test::renderer().gl_info();
  std::printf("%s", render::describe_gl(render_test::renderer()).c_str());
  if (const char* env = std::getenv("BUCKETDEM_GL")) {
    EXPECT_EQ(info.backend, env);
  }
  EXPECT_FALSE(info.renderer.empty());
  // "4.5 (Core Profile) Mesa 22.3.6" on Debian 12's llvmpipe
  const int major = std::atoi(info.version.c_str());
  EXPECT_GE(major, 3) << info.version;
}

TEST(GlContext, RendersTheSameFrameTwiceBitForBit) {
  render::FrameScene scene;
  scene.prototypes = {dem::ConvexPolyhedron::hull(std::vector<dem::Vec3>{
      {-0.5, -0.5, -0.5}, {0.5, -0.5, -0.5}, {0.5, 0.5, -0.5}, {-0.5, 0.5, -0.5},
      {-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5}, {0.5, 0.5, 0.5}, {-0.5, 0.5, 0.5}})};
  for (int i = 0; i < 5; ++i) scene.particles.push_back({0, {0.05 * i, 0.0, 0.02}, dem::Quat::Identity(), 0.04, 0.0});
  render::RenderSettings s;
  s.width_px = 160, s.height_px = 120;
  const render::Image a = render_test::renderer().render(scene, s), b = render_test::renderer().render(scene, s);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(GlContext, UnknownBackendNameIsRejected) {
  EXPECT_THROW(render::parse_gl_backend("vulkan"), render::GlError);
  EXPECT_EQ(render::parse_gl_backend("egl"), render::GlBackend::egl);
}
