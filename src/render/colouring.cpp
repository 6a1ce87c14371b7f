#include "render/colouring.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace render {

Rgb colour_map(double t) {
  // five viridis stops, linearly interpolated: dark blue -> teal -> green -> yellow
  static const Rgb stops[] = {{0.267f, 0.005f, 0.329f},
                              {0.231f, 0.322f, 0.545f},
                              {0.128f, 0.567f, 0.551f},
                              {0.369f, 0.789f, 0.383f},
                              {0.993f, 0.906f, 0.144f}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, int(t));
  const float f = float(t - i);
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = stops[i][k] + f * (stops[i + 1][k] - stops[i][k]);
  return c;
}

Rgb shape_colour(int prototype) {
  // Okabe-Ito colours: distinguishable for colour-blind readers (yellow left to the bucket)
  static const Rgb palette[] = {{0.00f, 0.45f, 0.70f}, {0.84f, 0.37f, 0.00f}, {0.00f, 0.62f, 0.45f},
                                {0.80f, 0.47f, 0.65f}, {0.34f, 0.71f, 0.91f}, {0.60f, 0.60f, 0.60f},
                                {0.35f, 0.20f, 0.10f}, {0.10f, 0.10f, 0.10f}};
  return palette[std::size_t(prototype) % (sizeof(palette) / sizeof(palette[0]))];
}

namespace {

// gravel tones varied per particle by a hash of its size, which is its own for life
// (sampled from a continuous curve): not of its index, which the engine changes
// when it re-sorts the particles in space (dem/particle_order.h)
Rgb gravel_colour(double size_m) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(size_m);
  std::uint32_t h = std::uint32_t(bits ^ (bits >> 32)) * 2654435761u;
  h ^= h >> 15;
  const float shade = 0.45f + 0.35f * float(h & 0xff) / 255.0f;
  const float warmth = 0.06f * float((h >> 8) & 0xff) / 255.0f;
  return {shade + warmth, shade, shade - warmth};
}

}  // namespace

ParticleColouring colour_particles(const FrameScene& scene, const RenderSettings& settings) {
  ParticleColouring out;
  const auto& particles = scene.particles;
  out.colours.resize(particles.size());
  if (settings.colour_by == ColourBy::shape || settings.colour_by == ColourBy::palette) {
    for (std::size_t i = 0; i < particles.size(); ++i)
      out.colours[i] = settings.colour_by == ColourBy::shape ? shape_colour(particles[i].prototype) : gravel_colour(particles[i].size_m);
    return out;
  }
  const bool by_height = settings.colour_by == ColourBy::height;
  auto value = [&](const ParticleInstance& p) { return by_height ? p.position_m.z() : p.speed_m_per_s; };
  out.encodes_value = true;
  out.quantity = by_height ? "height (m)" : "speed (m/s)";
  if (settings.colour_range) {
    out.range = *settings.colour_range;
  } else if (!particles.empty()) {
    const auto [lo, hi] = std::minmax_element(particles.begin(), particles.end(),
                                              [&](const auto& a, const auto& b) { return value(a) < value(b); });
    out.range = {by_height ? value(*lo) : 0.0, value(*hi)};
  }
  if (out.range[1] <= out.range[0]) out.range[1] = out.range[0] + (by_height ? 0.01 : 0.1);
  for (std::size_t i = 0; i < particles.size(); ++i)
    out.colours[i] = colour_map((value(particles[i]) - out.range[0]) / (out.range[1] - out.range[0]));
  return out;
}

}  // namespace render
