// LinearCursor (src/analysis/resampling.h) against interpolate_linear: the same bits for
// increasing queries (its use), for queries that go back, and outside the range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "analysis/resampling.h"
#include "analysis/seeded_random.h"

namespace analysis {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(LinearCursor, GivesInterpolateLinearsBitsForAnyQueryOrder) {
  SeededRandom random(7);
  std::vector<double> t, v;
  double time = 0.0;
  for (int i = 0; i < 500; ++i) {
    time += 0.005 + 0.01 * random.uniform();  // uneven steps
    t.push_back(time);
    v.push_back(std::sin(7.0 * time) + random.uniform());
  }
  LinearCursor cursor(t, v);
  int checked = 0;
  // increasing queries (a lagged record), then random ones, some outside the range
  for (double q = -0.1; q < time + 0.1; q += 0.0037, ++checked)
    ASSERT_TRUE(same_bits(cursor.at(q), interpolate_linear(t, v, q))) << q;
  for (int k = 0; k < 2000; ++k, ++checked) {
    const double q = (time + 0.2) * random.uniform() - 0.1;
    ASSERT_TRUE(same_bits(cursor.at(q), interpolate_linear(t, v, q))) << q;
  }
  // at the sample times themselves
  for (double q : t) ASSERT_TRUE(same_bits(cursor.at(q), interpolate_linear(t, v, q))) << q;
  EXPECT_GT(checked, 2500);
}

}  // namespace
}  // namespace analysis
