// How the OpenMP threads wait at the end of a parallel region. libgomp's default spins
// for up to about 300 000 turns: on a machine where another process holds a core, a
// waiting thread spins on the core the working one needs, and a run on 2 threads
// became 10 times slower (docs/benchmarks.md). libgomp reads its settings once, when
// it loads, before main: the policy is set by starting the program again with it in
// the environment.
#pragma once

namespace app {

// The spin count the program sets when the user set neither OMP_WAIT_POLICY nor
// GOMP_SPINCOUNT: a short spin (a few microseconds), then the thread sleeps.
inline constexpr const char* kDefaultSpinCount = "1000";

// If neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set: sets GOMP_SPINCOUNT and
// re-executes this program with the same arguments (returns only if that fails, or
// if nothing needed setting). Under valgrind or a debugger, set either variable: the
// new image would run outside the tool.
void ensure_wait_policy(char** argv);

}  // namespace app
