// Particles an orthographic view cannot see, found on the CPU before drawing. llvmpipe's
// cost is per triangle (binning, rasterising), not per pixel, so a pile 36 grains deep
// seen from the side costs many times what is visible; skipping buried grains removes
// that without changing a pixel.
//
// Conservative, hence exact: a convex particle surely covers every cell lying wholly inside
// its projected silhouette (the hull of its projected vertices), at a depth no farther than
// its farthest vertex. A particle is hidden when every cell its silhouette's bounding box
// touches (one cell of slack around it) is surely covered by something nearer than its
// nearest vertex.
#pragma once

#include <vector>

#include "dem/convex_polyhedron.h"
#include "render/camera.h"
#include "render/frame.h"

namespace render {

// hidden[k] for particles[k], seen through clip_from_world on a grid of width_px x height_px
// cells over the clip square; a perspective view hides nothing (its test would differ)
std::vector<char> hidden_particles(const std::vector<dem::ConvexPolyhedron>& prototypes,
                                   const std::vector<const ParticleInstance*>& particles,
                                   const Mat4f& clip_from_world, int width_px, int height_px);

}  // namespace render
