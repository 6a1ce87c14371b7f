// OpenMP settings shared by the stages. Below this many items a loop runs on one
// thread: waking threads costs more than a few dozen particles or pairs, and tests
// of one or two bodies would otherwise spend their time in OpenMP barriers.
// Serial and parallel loops give identical bits (each item writes its own slot).
#pragma once

namespace dem {

inline constexpr int kMinParallelItems = 64;

}  // namespace dem
