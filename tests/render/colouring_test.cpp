// The gravel palette colours a particle by its size, which it keeps for life, so a
// particle keeps its tone when the engine renumbers the particles (dem/particle_order.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "render/colouring.h"

namespace render {
namespace {

FrameScene scene_of_sizes(const std::vector<double>& sizes_m) {
  FrameScene scene;
  for (double size : sizes_m) {
    ParticleInstance p;
    p.size_m = size;
    scene.particles.push_back(p);
  }
  return scene;
}

TEST(GravelPalette, AParticleKeepsItsToneWhenTheParticlesAreRenumbered) {
  std::vector<double> sizes;
  for (int i = 0; i < 200; ++i) sizes.push_back(0.010 + 0.010 * ((i * 37) % 200) / 200.0 + 1e-7 * i);
  RenderSettings s;
  s.colour_by = ColourBy::palette;
  const ParticleColouring before = colour_particles(scene_of_sizes(sizes), s);
  std::vector<double> reversed(sizes.rbegin(), sizes.rend());
  const ParticleColouring after = colour_particles(scene_of_sizes(reversed), s);
  for (size_t i = 0; i < sizes.size(); ++i) {
    const Rgb& a = before.colours[i];
    const Rgb& b = after.colours[sizes.size() - 1 - i];
    EXPECT_EQ(std::tie(a[0], a[1], a[2]), std::tie(b[0], b[1], b[2])) << i;
  }
  // and the tones do vary from particle to particle
  std::set<std::tuple<float, float, float>> tones;
  for (const Rgb& c : before.colours) tones.insert({c[0], c[1], c[2]});
  EXPECT_GT(tones.size(), 100u);
}

}  // namespace
}  // namespace render
