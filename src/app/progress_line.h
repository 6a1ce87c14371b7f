// A one-line progress display on the terminal: stage, simulated time, wall time,
// ETA and speed; redrawn at most a few times a second. When stderr is not a terminal
// a log gets a line per stage change and one a minute during a long stage instead.
#pragma once

#include <chrono>
#include <string>

namespace app {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  ~ProgressLine();

  // fraction < 0: unknown (no bar, no ETA)
  void update(const std::string& stage, double sim_time_s, double fraction, double particle_steps_per_s);
  // a line that stays (stage changes, notes)
  void note(const std::string& line);
  void finish();

 private:
  bool terminal_;
  bool enabled_;
  bool drawn_ = false;
  std::string last_stage_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace app
