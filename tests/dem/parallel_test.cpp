#include "dem/parallel.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

std::vector<std::int64_t> running_sum(const std::vector<std::int64_t>& weight) {
  std::vector<std::int64_t> prefix(weight.size() + 1, 0);
  for (size_t k = 0; k < weight.size(); ++k) prefix[k + 1] = prefix[k] + weight[k];
  return prefix;
}

TEST(WeightedBlock, TheBlocksCoverEveryItemOnceInOrder) {
  std::vector<std::int64_t> weight;
  for (int k = 0; k < 1001; ++k) weight.push_back(k % 7 == 0 ? 8 : 1);
  const auto prefix = running_sum(weight);
  for (int threads = 1; threads <= 5; ++threads) {
    int next = 0;
    for (int t = 0; t < threads; ++t) {
      const auto [first, last] = dem::weighted_block(prefix, t, threads);
      EXPECT_EQ(first, next) << threads << " threads, block " << t;
      EXPECT_LE(first, last);
      next = last;
    }
    EXPECT_EQ(next, 1001) << threads << " threads";
  }
}

TEST(WeightedBlock, BlocksOfHeavyItemsHoldFewerItems) {
  // 800 items of weight 8, then 800 of weight 1: 7 200 in all, so the first of two
  // threads takes the first 450 items (3 600), the second the other 1 150
  std::vector<std::int64_t> weight(1600, 1);
  for (int k = 0; k < 800; ++k) weight[static_cast<size_t>(k)] = 8;
  const auto prefix = running_sum(weight);
  const auto [first, last] = dem::weighted_block(prefix, 0, 2);
  EXPECT_EQ(first, 0);
  const std::int64_t half = prefix.back() / 2;  // 3 600
  EXPECT_EQ(last, 450);                        // 450 * 8 = 3 600
  EXPECT_EQ(prefix[static_cast<size_t>(last)], half);
}

TEST(WeightedBlock, NoItemsGiveEmptyBlocks) {
  const std::vector<std::int64_t> prefix{0};
  for (int t = 0; t < 2; ++t) {
    const auto [first, last] = dem::weighted_block(prefix, t, 2);
    EXPECT_EQ(first, 0);
    EXPECT_EQ(last, 0);
  }
}

}  // namespace
