// The speed a progress line shows: particle-steps per second of wall time, measured over
// at least a second so that it does not flicker from one redraw to the next.
#pragma once

#include <chrono>

namespace app {

class SpeedMeter {
 public:
  using Clock = std::chrono::steady_clock;

  void start(Clock::time_point now);
  void count(double particle_steps) { since_ += particle_steps; }
  // the speed over the time since the last reading that was at least a second ago (0 before the first)
  double particle_steps_per_s(Clock::time_point now);

 private:
  Clock::time_point since_clock_{};
  double since_ = 0.0;
  double speed_ = 0.0;
};

}  // namespace app
