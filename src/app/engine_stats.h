// What the engine did during a dig, for run.json: contacts per step and where the wall
// time went (the split of bucketdem bench), so that a slow run can be told from a slow
// engine. Covers this process's part of the dig (a resumed run: the part after the resume).
#pragma once

#include "dem/state.h"
#include "scene/json_value.h"

namespace app {

class EngineStats {
 public:
  // starts counting from the state's stage timers as they are now
  explicit EngineStats(const dem::State& state);
  // one sample of the contact counts (call at a fixed interval, e.g. each load-cell row)
  void sample(const dem::State& state);
  scene::JsonValue json(const dem::State& state) const;

 private:
  double neighbour_s0_, detection_s0_, force_s0_, integration_s0_;
  std::int64_t builds0_;
  double samples_ = 0, particle_contacts_ = 0, part_contacts_ = 0, candidate_pairs_ = 0;
  double touching_ = 0, steady_ = 0;  // touching pairs, and those holding a steady face
};

}  // namespace app
