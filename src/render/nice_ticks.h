// Axis ticks at "nice" values (1, 2, 5 x 10^k), shared by the live force plot and
// the analysis reports' figures. No GL: callers without a context include it.
#pragma once

#include <vector>

namespace render {

// tick values covering [lo, hi], about `target` of them; none when hi <= lo
std::vector<double> nice_ticks(double lo, double hi, int target);

}  // namespace render
