// A test hook for the kill-and-resume tests (docs/run-output.md, "Resume"): with
// BUCKETDEM_KILL_AT_DIG_TIME_S=T in the environment a dig writes its checkpoint at the
// first step that reaches dig time T s and then kills itself with SIGKILL, so that a
// test kills a run right after a checkpoint at a known step, whatever the machine's load.
#pragma once

#include <optional>

namespace app {

// T from BUCKETDEM_KILL_AT_DIG_TIME_S; none when unset or empty. Throws
// scene::InputError when it is not a finite number of seconds.
std::optional<double> kill_at_dig_time_s();

// raises SIGKILL on this process: no destructor, no buffered output
[[noreturn]] void kill_this_process();

}  // namespace app
