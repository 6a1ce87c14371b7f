// A run as a list of named stages, each stepping the engine (dem::step) with its own model
// until it is done, with hooks called after every step: the recorder, the renderer, the
// progress line, the checkpoint writer. The pile protocol, the bench's bed and its timed
// steps and the dig all run through it, so each of them reads as its list of stages:
//
//   scene::RunDriver driver({{"settle", &settle_model, scene::until_step(1000)},
//                            {"relax", &model, scene::until_step(2000)}});
//   driver.add_hook([&](const dem::State& s) { recorder.after_step(s); });
//   driver.resume(stage_of_checkpoint);  // a run resumed from a checkpoint (its State mid-stage)
//   driver.run(state);
//
// Each step of a stage is: before_step (the bucket's velocity for the step), dem::step,
// after_step (the trajectory's pose, a settling check that ends the stage), then the hooks
// in the order they were added. A stage's done() is asked before each of its steps; a stage
// that is done when it begins takes no step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/model.h"
#include "dem/state.h"

namespace scene {

struct RunStage {
  std::string name;
  const dem::Model* model = nullptr;  // what dem::step integrates with; outlives the driver
  // true ends the stage. It may also do what ends it (the pile's fill takes the gate away
  // once its surface stands high enough): it is asked once before each step, never twice.
  std::function<bool(dem::State&)> done;
  std::function<void(dem::State&)> before_step = {};  // optional
  std::function<void(dem::State&)> after_step = {};   // optional
};

// a stage's done() for a stage that ends at a given step count of the State
std::function<bool(dem::State&)> until_step(std::int64_t step);

class RunDriver {
 public:
  using Hook = std::function<void(const dem::State&)>;

  explicit RunDriver(std::vector<RunStage> stages);

  // after every step of every stage, after the stage's after_step, in the order added
  void add_hook(Hook hook);

  // go on in stage `stage` (a run resumed from a checkpoint written in it, its State
  // mid-stage); stages.size(): the run is over
  void resume(std::size_t stage);

  // one step of the run: the stages that are done are passed, the first that is not takes
  // a step. False, with no step, once every stage is done.
  bool advance(dem::State& state);

  // advance until every stage is done
  void run(dem::State& state);

  std::size_t stage() const { return stage_; }  // stages.size() once over
  const std::string& stage_name() const;         // "done" once over
  std::int64_t stage_steps() const { return stage_steps_; }  // steps taken in this stage by this driver

 private:
  std::vector<RunStage> stages_;
  std::vector<Hook> hooks_;
  std::size_t stage_ = 0;
  std::int64_t stage_steps_ = 0;
};

}  // namespace scene
