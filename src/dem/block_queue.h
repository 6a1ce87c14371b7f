// Each thread's block of a loop's items (weighted_block), done from the front by its
// owner; a thread whose own block is done takes chunks from the back of the block with
// the most items left. The threads then finish together where the weights guessed the
// costs wrong (the bench's particle-part pairs: 0.40 s against 0.52 s per 200 steps),
// and each item is still done, step after step, by the thread that holds its data in
// its cache, but for the few taken at the end. Which thread does an item changes no bit:
// each item writes its own slot.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "dem/parallel.h"

namespace dem {

class BlockQueue {
 public:
  // the blocks of `threads` threads over the items with the running weights prefix
  // (n + 1 entries, prefix[0] = 0); a team with fewer threads takes the others' blocks
  BlockQueue(const std::vector<std::int64_t>& prefix, int threads) : range_(static_cast<size_t>(threads)) {
    for (int t = 0; t < threads; ++t) {
      const auto [first, last] = weighted_block(prefix, t, threads);
      range_[static_cast<size_t>(t)].front_back.store(pack(first, last), std::memory_order_relaxed);
    }
  }

  // The next chunk [begin, end) for thread `thread`; false once every item is taken.
  bool next(int thread, int& begin, int& end) {
    if (thread < static_cast<int>(range_.size()) && take_front(range_[static_cast<size_t>(thread)], begin, end))
      return true;
    while (true) {
      Range* fullest = nullptr;
      std::uint32_t most = 0;
      for (Range& r : range_) {
        const std::uint64_t v = r.front_back.load(std::memory_order_relaxed);
        if (back(v) > front(v) && back(v) - front(v) > most) most = back(v) - front(v), fullest = &r;
      }
      if (fullest == nullptr) return false;
      if (take_back(*fullest, begin, end)) return true;
    }
  }

 private:
  // the owner's chunk is larger (fewer atomic operations); a thief's smaller (the
  // threads finish within one of its chunks of each other)
  static constexpr std::uint32_t kOwnChunk = 32, kStolenChunk = 8;

  struct alignas(64) Range {  // one cache line each: the owners do not share lines
    std::atomic<std::uint64_t> front_back{0};  // the items not yet taken: front (low 32 bits), back
  };
  static std::uint64_t pack(std::uint32_t front, std::uint32_t back) { return std::uint64_t{back} << 32 | front; }
  static std::uint32_t front(std::uint64_t v) { return static_cast<std::uint32_t>(v); }
  static std::uint32_t back(std::uint64_t v) { return static_cast<std::uint32_t>(v >> 32); }

  static bool take_front(Range& r, int& begin, int& end) {
    std::uint64_t v = r.front_back.load(std::memory_order_relaxed);
    while (front(v) < back(v)) {
      const std::uint32_t f = front(v), b = back(v), taken = b - f < kOwnChunk ? b : f + kOwnChunk;
      if (r.front_back.compare_exchange_weak(v, pack(taken, b), std::memory_order_relaxed)) {
        begin = static_cast<int>(f), end = static_cast<int>(taken);
        return true;
      }
    }
    return false;
  }
  static bool take_back(Range& r, int& begin, int& end) {
    std::uint64_t v = r.front_back.load(std::memory_order_relaxed);
    while (front(v) < back(v)) {
      const std::uint32_t f = front(v), b = back(v), left = b - f < kStolenChunk ? f : b - kStolenChunk;
      if (r.front_back.compare_exchange_weak(v, pack(f, left), std::memory_order_relaxed)) {
        begin = static_cast<int>(left), end = static_cast<int>(b);
        return true;
      }
    }
    return false;
  }

  std::vector<Range> range_;
};

}  // namespace dem
