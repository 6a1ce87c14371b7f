#include "render/montage.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace render {

Image montage(const std::vector<Image>& panels, const MontageSettings& s) {
  if (panels.empty()) throw std::invalid_argument("montage of no panels");
  const int columns = std::max(1, std::min<int>(s.columns, int(panels.size())));
  const int rows = (int(panels.size()) + columns - 1) / columns;
  int cell_w = 0, cell_h = 0;
  for (const Image& p : panels) cell_w = std::max(cell_w, p.width), cell_h = std::max(cell_h, p.height);
  Image out(columns * cell_w + (columns + 1) * s.gap_px, rows * cell_h + (rows + 1) * s.gap_px, s.background);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Image& p = panels[i];
    const int x0 = s.gap_px + int(i % columns) * (cell_w + s.gap_px);
    const int y0 = s.gap_px + int(i / columns) * (cell_h + s.gap_px);
    for (int y = 0; y < p.height; ++y) std::memcpy(out.pixel(x0, y0 + y), p.row(y), std::size_t(p.width) * 4);
  }
  return out;
}

}  // namespace render
