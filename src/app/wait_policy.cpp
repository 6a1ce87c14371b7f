#include "app/wait_policy.h"

#include <unistd.h>

#include <cstdlib>

namespace app {

void ensure_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (::setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1) != 0) return;
  ::execv("/proc/self/exe", argv);  // returns only on failure: run on with libgomp's own policy
}

}  // namespace app
