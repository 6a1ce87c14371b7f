// An 8-bit RGBA image. Rows are stored bottom-up, as glReadPixels returns them;
// the PNG and MP4 writers flip for free (row pointers, negative stride), and the
// accessors count y from the top like every image viewer.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace render {

using Rgba8 = std::array<std::uint8_t, 4>;

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, bottom row first

  Image() = default;
  Image(int w, int h, Rgba8 fill = {0, 0, 0, 255}) : width(w), height(h), rgba(std::size_t(w) * h * 4) {
    for (std::size_t i = 0; i < rgba.size(); i += 4)
      for (int c = 0; c < 4; ++c) rgba[i + c] = fill[c];
  }

  // y counted from the top row
  std::uint8_t* pixel(int x, int y) { return &rgba[(std::size_t(height - 1 - y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(height - 1 - y) * width + x) * 4]; }
  Rgba8 at(int x, int y) const {
    const std::uint8_t* p = pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
  // row y (from the top) as stored
  const std::uint8_t* row(int y) const { return pixel(0, y); }
};

}  // namespace render
