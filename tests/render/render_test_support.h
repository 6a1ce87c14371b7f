// Helpers shared by the render tests: the process renderer, golden files, pixel statistics.
#pragma once

#include <string>

#include "render/image.h"
#include "render/image_diff.h"
#include "render/renderer.h"

namespace render_test {

render::Renderer& renderer();

// tests/render/golden/<name>.png; with BUCKETDEM_UPDATE_GOLDEN=1 the image is written there first
render::Image golden(const std::string& name, const render::Image& rendered);

// fraction of pixels in [x0, x1) x [y0, y1) (y from the top) for which `test` holds
template <class Predicate>
double fraction_where(const render::Image& image, int x0, int y0, int x1, int y1, Predicate test) {
  long hits = 0, total = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++total) hits += test(image.at(x, y)) ? 1 : 0;
  return total ? double(hits) / total : 0.0;
}

std::string describe(const render::ImageDiffResult& r);

}  // namespace render_test
