// OpenMP settings shared by the stages. Below this many items a loop runs on one
// thread: waking threads costs more than a few dozen particles or pairs, and tests
// of one or two bodies would otherwise spend their time in OpenMP barriers.
// Serial and parallel loops give identical bits (each item writes its own slot).
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace dem {

inline constexpr int kMinParallelItems = 64;

// The contiguous block [first, last) of items that thread `thread` of `threads`
// takes when the items' weights are shared out evenly. prefix: the running sum of
// the weights (n + 1 entries, prefix[0] = 0). The same blocks from step to step keep
// a thread's pairs, and their particles, in its own core's cache; a dynamic schedule
// sent them from core to core (on the bench's 2 threads the forces stage then ran
// twice as fast on its own as inside the step).
inline std::pair<int, int> weighted_block(const std::vector<std::int64_t>& prefix, int thread, int threads) {
  const int n = static_cast<int>(prefix.size()) - 1;
  auto cut = [&](int t) {
    if (t >= threads) return n;
    const std::int64_t target = prefix.back() * t / threads;
    return static_cast<int>(std::lower_bound(prefix.begin(), prefix.end(), target) - prefix.begin());
  };
  return {cut(thread), cut(thread + 1)};
}

}  // namespace dem
