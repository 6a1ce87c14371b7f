#include "app/engine_stats.h"

#include "dem/contact_stage.h"

namespace app {

EngineStats::EngineStats(const dem::State& state, const EngineCounts& before)
    : neighbour_s0_(state.work.neighbour_s),
      detection_s0_(state.work.detection_s),
      force_s0_(state.work.force_s),
      integration_s0_(state.work.integration_s),
      counts_(before) {
  if (counts_.builds_at_start < 0) counts_.builds_at_start = state.neighbours.builds;
}

void EngineStats::sample(const dem::State& state) {
  for (const dem::ContactGeometry& g : state.work.particle_contact) counts_.particle_contacts += g.touching ? 1.0 : 0.0;
  for (const dem::ContactGeometry& g : state.work.part_contact) counts_.part_contacts += g.touching ? 1.0 : 0.0;
  const dem::SteadyFaceCount c = dem::count_steady_faces(state);
  counts_.touching += static_cast<double>(c.touching);
  counts_.steady += static_cast<double>(c.steady);
  counts_.candidate_pairs += static_cast<double>(state.neighbours.particle_pairs.size());
  ++counts_.samples;
}

EngineFigures EngineStats::figures(const dem::State& state) const {
  const EngineCounts& c = counts_;
  const double n = c.samples > 0 ? c.samples : 1.0;
  const dem::Workspace& w = state.work;
  EngineFigures f;
  f.samples = static_cast<int>(c.samples);
  f.particle_contacts_per_step = c.particle_contacts / n;
  f.plate_contacts_per_step = c.part_contacts / n;
  f.candidate_pairs_per_step = c.candidate_pairs / n;
  f.steady_face_share = c.touching > 0 ? c.steady / c.touching : 0.0;
  f.neighbour_rebuilds = state.neighbours.builds - c.builds_at_start;
  f.neighbours_s = w.neighbour_s - neighbour_s0_;
  f.detection_s = w.detection_s - detection_s0_;
  f.forces_s = w.force_s - force_s0_;
  f.integration_s = w.integration_s - integration_s0_;
  return f;
}

scene::Json EngineFigures::json() const {
  return scene::Json{{"samples", samples},
                     {"particle_contacts_per_step", particle_contacts_per_step},
                     {"plate_contacts_per_step", plate_contacts_per_step},
                     {"candidate_pairs_per_step", candidate_pairs_per_step},
                     {"neighbour_rebuilds", neighbour_rebuilds},
                     {"steady_face_share", steady_face_share},
                     {"time_split_s", time_split_json()}};
}

scene::Json EngineFigures::time_split_json() const {
  return scene::Json{
      {"neighbours", neighbours_s}, {"detection", detection_s}, {"forces", forces_s}, {"integration", integration_s}};
}

}  // namespace app
