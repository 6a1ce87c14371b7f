#include "app/speed_meter.h"

namespace app {

void SpeedMeter::start(Clock::time_point now) {
  since_clock_ = now;
  since_ = 0.0;
}

double SpeedMeter::particle_steps_per_s(Clock::time_point now) {
  const double wall_s = std::chrono::duration<double>(now - since_clock_).count();
  if (wall_s > 1.0) {
    speed_ = since_ / wall_s;
    since_ = 0.0;
    since_clock_ = now;
  }
  return speed_;
}

}  // namespace app
