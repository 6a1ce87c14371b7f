// The scene's `bucket:` section (docs/scene-format.md): the mesh file whose objects
// are the bucket's convex parts (docs/bucket.md), made into a kinematic body of
// material kBucketMaterial, and the hull that decides which particles are its payload.
#pragma once

#include <filesystem>

#include "dem/convex_polyhedron.h"
#include "dem/model.h"
#include "dem/state.h"
#include "scene/config.h"

namespace scene {

struct Bucket {
  std::filesystem::path mesh_file;  // the renderer draws the same file
  dem::KinematicBody body;          // named "bucket", parts in the bucket frame (origin at the cutting edge)
  dem::ConvexPolyhedron hull;       // of every part's vertices: inside it is payload
};

// default_mesh_file: used when bucket.mesh is absent (the app passes assets/bucket.obj).
// Throws InputError for a missing file or a part that is not convex (named).
Bucket read_bucket(const Config& cfg, const std::filesystem::path& default_mesh_file);

// Mass of the particles whose centroids lie inside the hull at the bucket's pose (kg).
double payload_mass_kg(const Bucket& bucket, const dem::Pose& pose, const dem::State& state);

}  // namespace scene
