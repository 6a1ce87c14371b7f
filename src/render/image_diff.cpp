#include "render/image_diff.h"

#include <algorithm>
#include <vector>

namespace render {

namespace {

// For each pixel of `from`: how far its colour lies outside the per-channel range of
// the 3 x 3 neighbourhood in `to` (largest channel excess, 0..255). A pixel that equals
// a neighbour, or any blend of neighbours (an antialiased edge moved by part of a pixel),
// scores 0; a colour found nowhere nearby scores its distance from what is there.
std::vector<int> neighbourhood_excess(const Image& from, const Image& to) {
  const int w = from.width, h = from.height;
  std::vector<int> d(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::uint8_t* q = to.pixel(nx, ny);
          for (int c = 0; c < 3; ++c) lo[c] = std::min<int>(lo[c], q[c]), hi[c] = std::max<int>(hi[c], q[c]);
        }
      const std::uint8_t* p = from.pixel(x, y);
      int excess = 0;
      for (int c = 0; c < 3; ++c) excess = std::max({excess, lo[c] - p[c], p[c] - hi[c]});
      d[std::size_t(y) * w + x] = excess;
    }
  return d;
}

int largest_blob(const std::vector<char>& bad, int w, int h) {
  std::vector<char> seen(bad.size(), 0);
  std::vector<int> stack;
  int largest = 0;
  for (int start = 0; start < w * h; ++start) {
    if (!bad[start] || seen[start]) continue;
    int size = 0;
    stack.push_back(start);
    seen[start] = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      ++size;
      const int x = i % w, y = i / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int j = ny * w + nx;
          if (bad[j] && !seen[j]) seen[j] = 1, stack.push_back(j);
        }
    }
    largest = std::max(largest, size);
  }
  return largest;
}

}  // namespace

ImageDiffResult compare_images(const Image& a, const Image& b, const ImageDiffSettings& s) {
  ImageDiffResult r;
  if (a.width != b.width || a.height != b.height) {
    r.same_size = false;
    r.passed = false;
    r.bad_fraction = 1.0;
    return r;
  }
  const int w = a.width, h = a.height;
  const std::vector<int> ab = neighbourhood_excess(a, b), ba = neighbourhood_excess(b, a);
  std::vector<char> bad(ab.size());
  r.heat_map = Image(w, h);
  double sum = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      const int d = std::max(ab[i], ba[i]);
      sum += d;
      r.max_difference = std::max(r.max_difference, d);
      bad[i] = d > s.pixel_tolerance;
      r.bad_pixels += bad[i];
      const std::uint8_t* p = a.pixel(x, y);
      std::uint8_t* out = r.heat_map.pixel(x, y);
      if (bad[i]) {
        out[0] = 230, out[1] = 0, out[2] = 0;
      } else {
        // faded grey copy of A, tinted yellow by sub-threshold differences
        const int grey = 160 + (p[0] + p[1] + p[2]) / 9;
        const int tint = std::min(255, d * 255 / std::max(1, s.pixel_tolerance));
        out[0] = std::uint8_t(grey);
        out[1] = std::uint8_t(grey - tint * (grey - 170) / 255);
        out[2] = std::uint8_t(grey - tint * grey / 255);
      }
      out[3] = 255;
    }
  r.bad_fraction = double(r.bad_pixels) / (double(w) * h);
  r.mean_difference = sum / (double(w) * h);
  r.largest_blob_px = largest_blob(bad, w, h);
  r.passed = r.bad_fraction <= s.max_bad_fraction && r.largest_blob_px <= s.max_blob_px;
  return r;
}

}  // namespace render
