// Small deterministic scenes for the render tests: fixed particle poses, a five-plate
// bucket written as an OBJ by the test itself, two bin side plates, a force history.
#pragma once

#include <string>

#include "render/frame.h"
#include "render/render_settings.h"

namespace render_test {

// the paper's six prototype shapes, unit volume, principal frame
std::vector<dem::ConvexPolyhedron> six_prototypes();

// writes a five-plate bucket (bottom, back, top, two sides; 0.31 m wide, 5 mm plates) to
// `path`; the mesh frame has its origin at the cutting edge, x towards the pile
void write_bucket_obj(const std::string& path);

// the bucket OBJ path under the test's temp dir (written on first call)
const std::string& bucket_obj_path();

struct PileOptions {
  int columns = 14;           // particles along x at the base
  double size_m = 0.03;
  double bucket_x_m = -0.10;  // cutting edge position
};

// a triangular pile section of particles between two side plates, the bucket at its toe
render::FrameScene small_pile_scene(const PileOptions& options = {});

// 320 x 240, side view, deterministic
render::RenderSettings small_settings();

// an approximately 17 000-particle pile for the frame-time benchmark
render::FrameScene large_pile_scene(int particle_count);

}  // namespace render_test
