// PNG files through libpng: RGBA8 in, RGBA8 out.
#pragma once

#include <stdexcept>
#include <string>

#include "render/image.h"

namespace render {

struct ImageFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// written atomically (temp file, then rename); alpha dropped (rendered frames are opaque)
void write_png(const Image& image, const std::string& path);

// any PNG colour type or depth, converted to RGBA8; throws ImageFileError naming the file
Image read_png(const std::string& path);

}  // namespace render
