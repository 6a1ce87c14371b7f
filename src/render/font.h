// Glyph atlases rasterised by FreeType from a TrueType font (DejaVu Sans by default).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace render {

struct FontError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Glyph {
  int atlas_x = 0, atlas_y = 0;    // top-left in the atlas (px)
  int width = 0, height = 0;       // bitmap size (px)
  int bearing_x = 0, bearing_y = 0;  // pen to bitmap left / baseline to bitmap top (px)
  int advance = 0;                 // pen advance (px)
};

// printable ASCII at one pixel size
struct GlyphAtlas {
  int pixel_size = 0;
  int width = 0, height = 0;
  std::vector<std::uint8_t> coverage;  // width * height, top row first
  std::array<Glyph, 128> glyphs{};
  int ascender = 0;     // px above the baseline
  int line_height = 0;  // px
  int text_width(const std::string& text) const;
};

class Font {
 public:
  // throws FontError naming the file (and the Debian package) if it cannot be opened
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // built on first use, then cached
  const GlyphAtlas& atlas(int pixel_size);
  const std::string& path() const { return path_; }

 private:
  struct FreeTypeHandles;
  std::unique_ptr<FreeTypeHandles> ft_;
  std::string path_;
  std::map<int, std::unique_ptr<GlyphAtlas>> atlases_;
};

}  // namespace render
