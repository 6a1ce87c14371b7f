#include "app/progress_line.h"

#include <cstdio>

#include <unistd.h>

namespace app {
namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

}  // namespace

ProgressLine::ProgressLine(bool enabled)
    : terminal_(::isatty(STDERR_FILENO) != 0), enabled_(enabled), start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(const std::string& stage, double sim_time_s, double fraction,
                          double particle_steps_per_s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool new_stage = stage.substr(0, stage.find(':')) != last_stage_.substr(0, last_stage_.find(':'));
  if (!terminal_) {
    // a log gets each new stage and, on long stages, a line a minute to show it is alive
    if (new_stage || now - last_draw_ >= std::chrono::seconds(60)) {
      const double wall_s = std::chrono::duration<double>(now - start_).count();
      std::fprintf(stderr, "bucketdem: %s (t = %.2f s, wall %s, %.0fk p-steps/s)\n", stage.c_str(), sim_time_s,
                   clock_text(wall_s).c_str(), particle_steps_per_s / 1000.0);
      last_draw_ = now;
    }
    last_stage_ = stage;
    return;
  }
  if (!new_stage && now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  last_stage_ = stage;
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  std::string bar;
  if (fraction >= 0.0) {
    const int filled = static_cast<int>(20.0 * std::min(1.0, fraction));
    bar.assign(1, '[');
    bar.append(static_cast<size_t>(filled), '#');
    bar.append(static_cast<size_t>(20 - filled), '.');
    bar.append("] ");
  }
  std::string eta;
  if (fraction > 0.01) eta.append("  ETA ").append(clock_text(wall_s * (1.0 - fraction) / fraction));
  std::fprintf(stderr, "\r\033[K%s%s  t = %.3f s  wall %s%s  %.0fk p-steps/s", bar.c_str(), stage.c_str(), sim_time_s,
               clock_text(wall_s).c_str(), eta.c_str(), particle_steps_per_s / 1000.0);
  drawn_ = true;
}

void ProgressLine::note(const std::string& line) {
  if (!enabled_) return;
  if (drawn_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "bucketdem: %s\n", line.c_str());
  drawn_ = false;
}

void ProgressLine::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace app
