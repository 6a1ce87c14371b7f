#include "scene/bucket_settings.h"

#include "scene/input_error.h"
#include "scene/model_settings.h"
#include "scene/tool_mesh.h"

namespace scene {

Bucket read_bucket(const Config& cfg, const std::filesystem::path& default_mesh_file) {
  const Config section = cfg.section("bucket");
  Bucket b;
  b.mesh_file = default_mesh_file;
  if (auto file = section.get_file("mesh", "mesh file of the bucket, one convex object per part (docs/bucket.md)"))
    b.mesh_file = *file;
  std::vector<ToolPart> parts;
  try {
    parts = load_tool_mesh(b.mesh_file);
  } catch (const InputError& e) {
    section.fail("mesh", e.what());
  }
  b.body.name = "bucket";
  std::vector<dem::Vec3> points;
  for (ToolPart& p : parts) {
    points.insert(points.end(), p.shape.vertices().begin(), p.shape.vertices().end());
    b.body.parts.push_back({p.name, std::move(p.shape), kBucketMaterial});
  }
  b.hull = dem::ConvexPolyhedron::hull(points);
  return b;
}

double payload_mass_kg(const Bucket& bucket, const dem::Pose& pose, const dem::State& state) {
  const dem::Particles& p = state.particles;
  const dem::Quat to_bucket = pose.orientation.conjugate();
  double mass_kg = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    if (bucket.hull.contains(to_bucket * (p.position_m[i] - pose.position_m))) mass_kg += p.mass_kg[i];
  return mass_kg;
}

}  // namespace scene
