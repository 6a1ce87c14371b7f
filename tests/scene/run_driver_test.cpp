#include "scene/run_driver.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dem/state_hash.h"
#include "heap_fixture.h"

namespace {

using scene::test_fixtures::falling_heap;

// the stages step with their own models, one after another, and the hooks see every step
TEST(RunDriver, StepsEachStageWithItsModelUntilItIsDone) {
  auto heap = falling_heap();
  dem::Model damped = heap.model;
  damped.global_damping = 0.3;
  std::vector<std::string> log;
  scene::RunDriver driver({{"damped", &damped, scene::until_step(3),
                            [&](dem::State& s) { log.push_back("before " + std::to_string(s.step)); },
                            [&](dem::State& s) { log.push_back("after " + std::to_string(s.step)); }},
                           {"free", &heap.model, scene::until_step(5)}});
  driver.add_hook([&](const dem::State& s) { log.push_back(driver.stage_name() + " hook " + std::to_string(s.step)); });
  driver.run(heap.state);
  EXPECT_EQ(heap.state.step, 5);
  EXPECT_EQ(driver.stage_name(), "done");
  const std::vector<std::string> expected = {"before 0",       "after 1", "damped hook 1", "before 1",
                                             "after 2",        "damped hook 2", "before 2", "after 3",
                                             "damped hook 3",  "free hook 4",   "free hook 5"};
  EXPECT_EQ(log, expected);
  EXPECT_FALSE(driver.advance(heap.state));
  EXPECT_EQ(heap.state.step, 5);

  // the same steps by hand give the same State
  auto by_hand = falling_heap();
  for (int k = 0; k < 3; ++k) dem::step(damped, by_hand.state);
  for (int k = 0; k < 2; ++k) dem::step(by_hand.model, by_hand.state);
  EXPECT_EQ(dem::state_hash(by_hand.state), dem::state_hash(heap.state));
}

// a stage that is done when it begins takes no step; done() is asked once before each step
TEST(RunDriver, AsksDoneOnceBeforeEachStepAndSkipsAStageDoneAtItsStart) {
  auto heap = falling_heap();
  int asked = 0;
  scene::RunDriver driver({{"empty", &heap.model, [](dem::State&) { return true; }},
                           {"two", &heap.model, [&](dem::State& s) { return ++asked, s.step >= 2; }}});
  EXPECT_TRUE(driver.advance(heap.state));
  EXPECT_EQ(driver.stage(), 1u);
  EXPECT_EQ(driver.stage_steps(), 1);
  driver.run(heap.state);
  EXPECT_EQ(heap.state.step, 2);
  EXPECT_EQ(asked, 3);  // before steps 1 and 2, and the one that ended it
}

// a run resumed in its second stage goes on there: the same State as the run that was not stopped
TEST(RunDriver, ResumesMidStage) {
  auto whole = falling_heap();
  dem::Model damped = whole.model;
  damped.global_damping = 0.3;
  const auto stages = [&](dem::Model& free) {
    return std::vector<scene::RunStage>{{"damped", &damped, scene::until_step(2)}, {"free", &free, scene::until_step(6)}};
  };
  scene::RunDriver(stages(whole.model)).run(whole.state);

  auto part = falling_heap();
  scene::RunDriver first(stages(part.model));
  while (part.state.step < 4) ASSERT_TRUE(first.advance(part.state));
  dem::State checkpoint = part.state;  // the copy a checkpoint would restore
  scene::RunDriver resumed(stages(part.model));
  resumed.resume(1);
  resumed.run(checkpoint);
  EXPECT_EQ(checkpoint.step, 6);
  EXPECT_EQ(dem::state_hash(checkpoint), dem::state_hash(whole.state));

  scene::RunDriver over(stages(part.model));
  over.resume(2);
  EXPECT_FALSE(over.advance(checkpoint));
  EXPECT_THROW(over.resume(3), std::logic_error);
}

TEST(RunDriver, RefusesAStageWithoutModelOrDone) {
  EXPECT_THROW(scene::RunDriver({{"no model", nullptr, scene::until_step(1)}}), std::logic_error);
  dem::Model m;
  EXPECT_THROW(scene::RunDriver({{"no done", &m, {}}}), std::logic_error);
}

}  // namespace
