// What the engine did during a dig, for run.json and `bench --workload dig`: contacts
// per step and where the wall time went, so that a slow run can be told from a slow
// engine. Covers this process's part of the dig (a resumed run: the part after the resume).
#pragma once

#include <cstdint>

#include "dem/state.h"
#include "scene/json_value.h"

namespace app {

struct EngineFigures {
  int samples = 0;
  double particle_contacts_per_step = 0.0;  // touching particle pairs, mean over the samples
  double plate_contacts_per_step = 0.0;     // touching particle-part pairs
  double candidate_pairs_per_step = 0.0;
  double steady_face_share = 0.0;           // of the touching pairs, those holding a steady face
  std::int64_t neighbour_rebuilds = 0;
  // wall time of the step's stages (s)
  double neighbours_s = 0.0, detection_s = 0.0, forces_s = 0.0, integration_s = 0.0;

  double stages_s() const { return neighbours_s + detection_s + forces_s + integration_s; }
  scene::JsonValue json() const;
  scene::JsonValue time_split_json() const;  // the four stages' times (s)
};

class EngineStats {
 public:
  // starts counting from the state's stage timers as they are now
  explicit EngineStats(const dem::State& state);
  // one sample of the contact counts (call at a fixed interval, e.g. each load-cell row)
  void sample(const dem::State& state);
  EngineFigures figures(const dem::State& state) const;

 private:
  double neighbour_s0_, detection_s0_, force_s0_, integration_s0_;
  std::int64_t builds0_;
  double samples_ = 0, particle_contacts_ = 0, part_contacts_ = 0, candidate_pairs_ = 0;
  double touching_ = 0, steady_ = 0;  // touching pairs, and those holding a steady face
};

}  // namespace app
