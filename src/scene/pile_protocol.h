// The paper's pile protocol as a state machine that advances one step at a time:
//   fill:  drop batches of particles (GSD sizes, prototypes in proportion, random
//          orientations; scene::fill_region) into the pile box from above the
//          particles already there, each allowed to settle, until the settled
//          surface stands at fill_margin x H;
//   cut:   (only with pile.cut_slope_deg > 0) every particle above the plane rising from
//          the gate's foot at that angle is removed, the gate still in place;
//   flow:  the gate goes (BodyState::active = false), at once or, with
//          pile.gate_lift_speed_m_s > 0, once it has risen clear of the grains, and the pile
//          flows until it settles; with pile.mode bed the gate stays and the fill settles;
//   trim:  every particle whose centroid is above H is removed (a level bed's strike-off),
//          the rest settles;
//   done.
// fill, flow and trim are the stages of a scene::RunDriver; the protocol's progress is plain
// data, saved with checkpoints, so a killed run resumes exactly where it was.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem/grain_size_distribution.h"
#include "dem/model.h"
#include "dem/state.h"
#include "scene/bin_settings.h"
#include "scene/pile_settings.h"
#include "scene/run_driver.h"
#include "scene/settling.h"

namespace scene {

enum class PileStage : std::int32_t { fill = 0, flow = 1, trim = 2, done = 3 };
const char* pile_stage_name(PileStage stage);

struct PileProgress {
  PileStage stage = PileStage::fill;
  std::int32_t batches = 0;        // drops so far
  std::int32_t batch_settling = 0; // 1 while the last drop has not settled
  std::int32_t unsettled_stages = 0;  // stages that ended at settle.max_s
  std::int32_t removed_by_trim = 0;
  double surface_m = 0.0;          // settled surface in the box after the last drop
  SettleWatch watch;
  std::int32_t removed_by_cut = 0;  // last: checkpoints written before it existed still load
};

class PileProtocol {
 public:
  // model: the bin (bodies of `bin`, the gate at bin.gate_body) and soil; the State
  // holds the bodies. seed draws every particle.
  PileProtocol(const dem::Model& model, const BinBodies& bin, const dem::GrainSizeDistribution& gsd,
               const PileSettings& settings, std::uint64_t seed, PileProgress progress = {});
  PileProtocol(const PileProtocol&) = delete;  // its stages refer to it
  PileProtocol& operator=(const PileProtocol&) = delete;

  // the run of the stages, resumed at progress.stage: hooks added to it are called after
  // every step (a video, the progress line, checkpoints); run() makes the pile
  RunDriver& driver() { return driver_; }

  // One step of the protocol (a drop or a trim happens between steps). Returns false
  // once done. Throws std::runtime_error when the box cannot hold enough particles.
  bool advance(dem::State& state) { return driver_.advance(state); }

  const PileProgress& progress() const { return progress_; }
  // "fill, drop 3 settling (surface 0.21 m of 0.25 m)", for progress lines
  std::string describe() const;

 private:
  std::vector<RunStage> stages();
  bool fill_is_done(dem::State& state);       // the surface high enough: the slope cut, the gate gone
  void drop_once_settled(dem::State& state);  // the next batch, once the last one settled
  void watch_drop(const dem::State& state);
  void trim_once_flowed(dem::State& state);   // the flow settled: what stands above H removed
  bool gate_still_rising(dem::State& state);  // pile.gate_lift_speed_m_s: the gate goes once clear
  void end_once_trimmed(const dem::State& state);
  void drop_batch(dem::State& state);
  void cut_slope(dem::State& state);  // pile.cut_slope_deg: remove what stands above the slope
  double box_surface_m(const dem::State& state) const;

  const dem::Model& model_;
  dem::Model fill_model_;  // the model with fill_global_damping
  BinBodies bin_;
  dem::GrainSizeDistribution gsd_;
  PileSettings settings_;
  std::uint64_t seed_;
  PileProgress progress_;
  bool gate_rising_ = false;  // for describe() only: the state says it (gate active in the flow)
  RunDriver driver_;  // last: its stages use the members above
};

}  // namespace scene
