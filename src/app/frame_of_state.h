// The renderer's frame description filled from the engine's Model and State.
#pragma once

#include "dem/model.h"
#include "dem/state.h"
#include "render/frame.h"

namespace app {

// particles as instances of the model's prototypes; every body part drawn as a
// box (its axis-aligned extent), which is exact for the slabs of bins and beds
render::FrameScene frame_of_state(const dem::Model& model, const dem::State& state);

}  // namespace app
