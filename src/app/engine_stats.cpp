#include "app/engine_stats.h"

#include "dem/contact_stage.h"

namespace app {

EngineStats::EngineStats(const dem::State& state)
    : neighbour_s0_(state.work.neighbour_s),
      detection_s0_(state.work.detection_s),
      force_s0_(state.work.force_s),
      integration_s0_(state.work.integration_s),
      builds0_(state.neighbours.builds) {}

void EngineStats::sample(const dem::State& state) {
  for (const dem::ContactGeometry& g : state.work.particle_contact) particle_contacts_ += g.touching ? 1.0 : 0.0;
  for (const dem::ContactGeometry& g : state.work.part_contact) part_contacts_ += g.touching ? 1.0 : 0.0;
  const dem::SteadyFaceCount c = dem::count_steady_faces(state);
  touching_ += static_cast<double>(c.touching);
  steady_ += static_cast<double>(c.steady);
  candidate_pairs_ += static_cast<double>(state.neighbours.particle_pairs.size());
  ++samples_;
}

EngineFigures EngineStats::figures(const dem::State& state) const {
  const double n = samples_ > 0 ? samples_ : 1.0;
  const dem::Workspace& w = state.work;
  EngineFigures f;
  f.samples = static_cast<int>(samples_);
  f.particle_contacts_per_step = particle_contacts_ / n;
  f.plate_contacts_per_step = part_contacts_ / n;
  f.candidate_pairs_per_step = candidate_pairs_ / n;
  f.steady_face_share = touching_ > 0 ? steady_ / touching_ : 0.0;
  f.neighbour_rebuilds = state.neighbours.builds - builds0_;
  f.neighbours_s = w.neighbour_s - neighbour_s0_;
  f.detection_s = w.detection_s - detection_s0_;
  f.forces_s = w.force_s - force_s0_;
  f.integration_s = w.integration_s - integration_s0_;
  return f;
}

scene::JsonValue EngineFigures::json() const {
  return scene::JsonValue::object()
      .set("samples", samples)
      .set("particle_contacts_per_step", particle_contacts_per_step)
      .set("plate_contacts_per_step", plate_contacts_per_step)
      .set("candidate_pairs_per_step", candidate_pairs_per_step)
      .set("neighbour_rebuilds", neighbour_rebuilds)
      .set("steady_face_share", steady_face_share)
      .set("time_split_s", time_split_json());
}

scene::JsonValue EngineFigures::time_split_json() const {
  return scene::JsonValue::object()
      .set("neighbours", neighbours_s)
      .set("detection", detection_s)
      .set("forces", forces_s)
      .set("integration", integration_s);
}

}  // namespace app
