#include "app/kill_hook.h"

#include <csignal>
#include <cmath>
#include <cstdlib>
#include <string>

#include "scene/input_error.h"

namespace app {

std::optional<double> kill_at_dig_time_s() {
  const char* env = std::getenv("BUCKETDEM_KILL_AT_DIG_TIME_S");
  if (env == nullptr || *env == '\0') return std::nullopt;
  char* end = nullptr;
  const double t = std::strtod(env, &end);
  if (*end != '\0' || !std::isfinite(t))
    throw scene::InputError(std::string("BUCKETDEM_KILL_AT_DIG_TIME_S=") + env + ": expected a number of seconds");
  return t;
}

void kill_this_process() {
  std::raise(SIGKILL);
  std::abort();  // not reached: SIGKILL cannot be caught
}

}  // namespace app
