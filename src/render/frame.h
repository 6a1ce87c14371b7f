// What the renderer draws: one frame described in plain data, filled by the scene
// layer from Model + State (or from a saved snapshot). No physics calls, no GL.
//
// Axes (same as the physics): x along the bin (the bucket pushes towards +x or -x),
// y lateral (across the bin, the bucket's width), z up. SI units: m, s, m/s, N.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dem/convex_polyhedron.h"
#include "dem/types.h"

namespace render {

using Rgb = std::array<float, 3>;  // linear 0..1 per channel

struct ParticleInstance {
  int prototype = 0;                        // index into FrameScene::prototypes
  dem::Vec3 position_m = dem::Vec3::Zero();  // centroid
  dem::Quat orientation = dem::Quat::Identity();  // principal frame -> world
  double size_m = 0.01;                     // the unit-volume prototype scaled by size: volume = size^3
  double speed_m_per_s = 0.0;               // only for colouring by speed
};

// a tool drawn from its mesh file (the same file the physics loads), e.g. assets/bucket.obj
struct ToolMesh {
  std::string mesh_path;                    // any format assimp reads; all objects are drawn
  dem::Pose pose;                           // world point = position + orientation * mesh point (m)
  Rgb colour = {0.80f, 0.62f, 0.10f};       // loader yellow
};

// a bin plate (side wall, end plate, gate): a box
struct BinPlate {
  dem::Vec3 centre_m = dem::Vec3::Zero();
  dem::Vec3 half_extents_m = dem::Vec3::Constant(0.005);
  dem::Quat orientation = dem::Quat::Identity();
};

struct ForceSample {
  double time_s = 0.0;
  double horizontal_N = 0.0;  // positive = soil resisting the push (paper's sign)
  double vertical_N = 0.0;    // positive = downward on the bucket
};

struct FrameScene {
  std::vector<dem::ConvexPolyhedron> prototypes;  // unit volume, principal frame
  std::vector<std::string> prototype_names;       // legend labels when colouring by shape (may be empty)
  std::vector<ParticleInstance> particles;
  std::vector<ToolMesh> tools;
  std::vector<BinPlate> bin_plates;
  double floor_height_m = 0.0;                    // z of the floor

  double time_s = 0.0;                            // stamped as "T = 8.8 s"

  // force plot: simulated series up to time_s; measured series (optional) drawn dashed
  std::vector<ForceSample> simulated_forces;
  std::vector<ForceSample> measured_forces;
  // fixed plot axes, so a video does not rescale as it plays; computed from the data if absent
  std::optional<std::array<double, 2>> plot_time_range_s;
  std::optional<std::array<double, 2>> plot_force_range_N;
};

}  // namespace render
