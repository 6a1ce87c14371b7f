#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <filesystem>

namespace render {

struct Font::FreeTypeHandles {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FreeTypeHandles() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

int GlyphAtlas::text_width(const std::string& text) const {
  int w = 0;
  for (unsigned char c : text) w += glyphs[c < 128 ? c : '?'].advance;
  return w;
}

Font::Font(const std::string& path) : ft_(std::make_unique<FreeTypeHandles>()), path_(path) {
  if (!std::filesystem::exists(path))
    throw FontError("font " + path + " not found (Debian: apt-get install fonts-dejavu-core, or set another font)");
  if (FT_Init_FreeType(&ft_->library)) throw FontError("cannot initialise FreeType");
  if (FT_New_Face(ft_->library, path.c_str(), 0, &ft_->face)) throw FontError("FreeType cannot open font " + path);
}

Font::~Font() = default;

const GlyphAtlas& Font::atlas(int pixel_size) {
  auto& slot = atlases_[pixel_size];
  if (slot) return *slot;
  FT_Face face = ft_->face;
  if (FT_Set_Pixel_Sizes(face, 0, FT_UInt(pixel_size)))
    throw FontError("font " + path_ + " has no size " + std::to_string(pixel_size) + " px");
  auto atlas = std::make_unique<GlyphAtlas>();
  atlas->pixel_size = pixel_size;
  atlas->ascender = int(face->size->metrics.ascender >> 6);
  atlas->line_height = int(face->size->metrics.height >> 6);
  // shelf packing into a fixed-width atlas; rows as tall as the line
  atlas->width = 16 * (pixel_size + 2);
  const int row_height = atlas->line_height + 2;
  struct Bitmap {
    int w, h;
    std::vector<std::uint8_t> pixels;
  };
  std::array<Bitmap, 128> bitmaps{};
  int x = 0, y = 0;
  for (int c = 32; c < 127; ++c) {
    if (FT_Load_Char(face, FT_ULong(c), FT_LOAD_RENDER)) throw FontError("font " + path_ + " lacks glyph " + char(c));
    const FT_Bitmap& b = face->glyph->bitmap;
    Glyph& g = atlas->glyphs[c];
    g.width = int(b.width);
    g.height = std::min(int(b.rows), row_height - 1);
    g.bearing_x = face->glyph->bitmap_left;
    g.bearing_y = face->glyph->bitmap_top;
    g.advance = int(face->glyph->advance.x >> 6);
    if (x + g.width + 1 > atlas->width) {
      x = 0;
      y += row_height;
    }
    g.atlas_x = x;
    g.atlas_y = y;
    bitmaps[c] = {g.width, g.height, std::vector<std::uint8_t>(std::size_t(g.width) * g.height)};
    for (int r = 0; r < g.height; ++r)
      for (int k = 0; k < g.width; ++k) bitmaps[c].pixels[std::size_t(r) * g.width + k] = b.buffer[r * b.pitch + k];
    x += g.width + 1;
  }
  atlas->height = y + row_height;
  atlas->coverage.assign(std::size_t(atlas->width) * atlas->height, 0);
  for (int c = 32; c < 127; ++c) {
    const Glyph& g = atlas->glyphs[c];
    for (int r = 0; r < g.height; ++r)
      std::copy_n(&bitmaps[c].pixels[std::size_t(r) * g.width], g.width,
                  &atlas->coverage[std::size_t(g.atlas_y + r) * atlas->width + g.atlas_x]);
  }
  slot = std::move(atlas);
  return *slot;
}

}  // namespace render
