// A tool (the bucket) at its pose as VTK XML PolyData (.vtp) for ParaView: the convex parts
// the engine collides with, moved into the world, as polygons with cell data part (the part's
// index); field data TIME, position_m and orientation_wxyz (the pose, body to world) and
// force_N (the soil's force on it). Written atomically.
#pragma once

#include <filesystem>

#include "dem/model.h"
#include "dem/state.h"

namespace scene {

// Throws OutputError when the file cannot be written.
void write_tool_vtp(const std::filesystem::path& file, double time_s, const dem::KinematicBody& body,
                    const dem::BodyState& state);

}  // namespace scene
