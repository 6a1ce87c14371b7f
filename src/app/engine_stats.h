// What the engine did during a dig, for run.json and `bench --workload dig`: contacts
// per step and where the wall time went, so that a slow run can be told from a slow
// engine. The counts cover the whole dig (a resumed run goes on from the checkpoint's); the
// stages' wall times cover this process's part of it.
#pragma once

#include <cstdint>

#include "dem/state.h"
#include "scene/json_file.h"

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
  scene::Json json() const;
  scene::Json time_split_json() const;  // the four stages' times (s)
};

// the samples' sums so far (plain data, kept in a dig checkpoint)
struct EngineCounts {
  double samples = 0, particle_contacts = 0, part_contacts = 0, candidate_pairs = 0;
  double touching = 0, steady = 0;    // touching pairs, and those holding a steady face
  std::int64_t builds_at_start = -1;  // neighbour-list builds when counting began; -1: the state's now
};

class EngineStats {
 public:
  // starts timing from the state's stage timers as they are now, counting from before
  explicit EngineStats(const dem::State& state, const EngineCounts& before = EngineCounts());
  // one sample of the contact counts (call at a fixed interval, e.g. each load-cell row)
  void sample(const dem::State& state);
  EngineFigures figures(const dem::State& state) const;
  const EngineCounts& counts() const { return counts_; }

 private:
  double neighbour_s0_, detection_s0_, force_s0_, integration_s0_;
  EngineCounts counts_;
};

}  // namespace app
