// The renderer's frame description filled from the engine's Model and State.
#pragma once

#include <filesystem>

#include "dem/model.h"
#include "dem/state.h"
#include "render/frame.h"

namespace app {

struct FrameOptions {
  // the mesh file the bucket's physics was loaded from (assets/bucket.obj); empty: the
  // bucket body, if any, is drawn like the other bodies (a box per part)
  std::filesystem::path bucket_mesh;
  // index of the bucket in Model::bodies; -1: the body named "bucket", if any
  int bucket_body = -1;
};

// the body drawn from options.bucket_mesh, or -1 (no mesh, or no such body)
int bucket_body_index(const dem::Model& model, const FrameOptions& options);

// particles as instances of the model's prototypes; the bucket body drawn from its mesh
// (its BodyState pose: tool frame -> world); inactive bodies (a removed gate) left out;
// every other body part drawn as a box (its axis-aligned extent), which is exact for the
// slabs of bins and beds
render::FrameScene frame_of_state(const dem::Model& model, const dem::State& state,
                                  const FrameOptions& options = {});

}  // namespace app
