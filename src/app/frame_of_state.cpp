#include "app/frame_of_state.h"

#include <stdexcept>

namespace app {

int bucket_body_index(const dem::Model& model, const FrameOptions& options) {
  if (options.bucket_mesh.empty()) return -1;
  if (options.bucket_body >= 0) {
    if (std::size_t(options.bucket_body) >= model.bodies.size())
      throw std::invalid_argument("bucket body " + std::to_string(options.bucket_body) + " does not exist (" +
                                  std::to_string(model.bodies.size()) + " bodies)");
    return options.bucket_body;
  }
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    if (model.bodies[b].name == "bucket") return int(b);
  return -1;
}

render::FrameScene frame_of_state(const dem::Model& model, const dem::State& state, const FrameOptions& options) {
  render::FrameScene frame;
  for (const dem::ParticleShape& s : model.shapes) {
    frame.prototypes.push_back(s.shape);
    frame.prototype_names.push_back(s.name);
  }
  const dem::Particles& p = state.particles;
  frame.particles.reserve(p.size());
  for (size_t i = 0; i < p.size(); ++i)
    frame.particles.push_back({p.shape[i], p.position_m[i], p.orientation[i], p.size_m[i], p.velocity_m_s[i].norm()});
  const int bucket = bucket_body_index(model, options);
  double floor_z = 0.0;
  bool have_floor = false;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    if (!state.bodies[b].active) continue;
    if (int(b) == bucket) {
      render::ToolMesh tool;  // the default colour (loader yellow)
      tool.mesh_path = options.bucket_mesh.string();
      tool.pose = state.bodies[b].pose;
      frame.tools.push_back(tool);
      continue;
    }
    for (const dem::KinematicPart& part : model.bodies[b].parts) {
      dem::Vec3 lo = dem::Vec3::Constant(1e300), hi = dem::Vec3::Constant(-1e300);
      for (const dem::Vec3& v : part.shape.vertices()) {
        const dem::Vec3 w = state.bodies[b].pose.to_world(v);
        lo = lo.cwiseMin(w);
        hi = hi.cwiseMax(w);
      }
      // the lowest-topped wide part is the floor; the renderer draws its own floor there
      const bool wide = (hi - lo).x() > 4 * (hi - lo).z() && (hi - lo).y() > 4 * (hi - lo).z();
      if (wide && (!have_floor || hi.z() < floor_z)) {
        floor_z = hi.z();
        have_floor = true;
        continue;
      }
      frame.bin_plates.push_back({0.5 * (lo + hi), 0.5 * (hi - lo), dem::Quat::Identity()});
    }
  }
  frame.floor_height_m = floor_z;
  frame.time_s = state.time_s;
  return frame;
}

}  // namespace app
