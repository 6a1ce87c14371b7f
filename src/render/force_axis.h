// The force plot's fixed vertical range. A video's axis must not rescale as it plays
// (a curve that jumps every frame cannot be read), yet every sample must fit. So the
// range starts from what the dig is expected to reach and grows only by doubling a side
// the data leave: it changes at most a few times in a run and never shrinks.
#pragma once

#include <array>
#include <span>

#include "render/frame.h"

namespace render {

// [-peak/5, peak], peak = expected_peak_N rounded up to 1, 2, 2.5 or 5 x 10^k N (at least
// 1 N): the horizontal force's limit and the payload's weight sit inside it, and the few
// newtons of negative vertical force while the bucket penetrates show below zero
std::array<double, 2> starting_force_range_N(double expected_peak_N);

// range_N with each side doubled until every sample's horizontal and vertical force lies
// inside (a side at zero is first set to 1/5 of the other's magnitude)
std::array<double, 2> grow_force_range_N(std::array<double, 2> range_N, std::span<const ForceSample> series);

}  // namespace render
