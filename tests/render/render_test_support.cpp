#include "render_test_support.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "render/png_io.h"

namespace render_test {

render::Renderer& renderer() { return render::shared_renderer(); }

render::Image golden(const std::string& name, const render::Image& rendered) {
  const std::string path = std::string(BUCKETDEM_RENDER_GOLDEN_DIR) + "/" + name + ".png";
  if (const char* update = std::getenv("BUCKETDEM_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    std::filesystem::create_directories(BUCKETDEM_RENDER_GOLDEN_DIR);
    render::write_png(rendered, path);
  }
  return render::read_png(path);
}

std::string describe(const render::ImageDiffResult& r) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "bad %ld px (%.4f%%), largest blob %d px, max diff %d, mean %.3f",
                r.bad_pixels, 100.0 * r.bad_fraction, r.largest_blob_px, r.max_difference, r.mean_difference);
  return buffer;
}

}  // namespace render_test
