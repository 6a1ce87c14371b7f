#include "app/frame_of_state.h"

#include <optional>
#include <stdexcept>
#include <vector>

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
  // every other part as a box; the floor is decided over all of them first, because a
  // part can only be known not to be the floor once the lowest wide part has been seen
  struct Box {
    dem::Vec3 lo, hi;
  };
  std::vector<Box> boxes;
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
      Box box{dem::Vec3::Constant(1e300), dem::Vec3::Constant(-1e300)};
      for (const dem::Vec3& v : part.shape.vertices()) {
        const dem::Vec3 w = state.bodies[b].pose.to_world(v);
        box.lo = box.lo.cwiseMin(w);
        box.hi = box.hi.cwiseMax(w);
      }
      boxes.push_back(box);
    }
  }
  // the lowest-topped wide part is the floor; the renderer draws its own floor there
  std::optional<std::size_t> floor_part;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const dem::Vec3 e = boxes[i].hi - boxes[i].lo;
    const bool wide = e.x() > 4 * e.z() && e.y() > 4 * e.z();
    if (wide && (!floor_part || boxes[i].hi.z() < boxes[*floor_part].hi.z())) floor_part = i;
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (i != floor_part)
      frame.bin_plates.push_back(
          {0.5 * (boxes[i].lo + boxes[i].hi), 0.5 * (boxes[i].hi - boxes[i].lo), dem::Quat::Identity()});
  frame.floor_height_m = floor_part ? boxes[*floor_part].hi.z() : 0.0;
  frame.time_s = state.time_s;
  return frame;
}

}  // namespace app
