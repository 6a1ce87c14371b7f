// Particle colours: by shape, by height, by speed or a fixed gravel palette, and
// what the legend has to say about them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/frame.h"
#include "render/render_settings.h"

namespace render {

// perceptually ordered colour map (viridis-like), t in [0, 1]
Rgb colour_map(double t);

// distinct colour of prototype i (shape legend)
Rgb shape_colour(int prototype);

struct ParticleColouring {
  std::vector<Rgb> colours;        // one per particle
  bool encodes_value = false;      // height or speed: colour bar legend
  std::array<double, 2> range{};   // m or m/s, the colour bar's ends
  std::string quantity;            // "height (m)" / "speed (m/s)"
};

ParticleColouring colour_particles(const FrameScene& scene, const RenderSettings& settings);

}  // namespace render
