#include "scene/run_driver.h"

#include <stdexcept>
#include <utility>

#include "dem/step.h"

namespace scene {

std::function<bool(dem::State&)> until_step(std::int64_t step) {
  return [step](dem::State& state) { return state.step >= step; };
}

RunDriver::RunDriver(std::vector<RunStage> stages) : stages_(std::move(stages)) {
  for (const RunStage& s : stages_)
    if (!s.model || !s.done) throw std::logic_error("run stage " + s.name + " needs a model and a done()");
}

void RunDriver::add_hook(Hook hook) { hooks_.push_back(std::move(hook)); }

void RunDriver::resume(std::size_t stage) {
  if (stage > stages_.size()) throw std::logic_error("run: no stage " + std::to_string(stage) + " to resume");
  stage_ = stage;
  stage_steps_ = 0;
}

bool RunDriver::advance(dem::State& state) {
  while (stage_ < stages_.size() && stages_[stage_].done(state)) {
    ++stage_;
    stage_steps_ = 0;
  }
  if (stage_ == stages_.size()) return false;
  const RunStage& stage = stages_[stage_];
  if (stage.before_step) stage.before_step(state);
  dem::step(*stage.model, state);
  ++stage_steps_;
  if (stage.after_step) stage.after_step(state);
  for (const Hook& hook : hooks_) hook(state);
  return true;
}

void RunDriver::run(dem::State& state) {
  while (advance(state)) {
  }
}

const std::string& RunDriver::stage_name() const {
  static const std::string over = "done";
  return stage_ < stages_.size() ? stages_[stage_].name : over;
}

}  // namespace scene
