// PNG files through libpng: RGBA8 in, RGBA8 out.
#pragma once

#include <stdexcept>
#include <string>

#include "render/image.h"

namespace render {

struct ImageFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// a PNG that cannot be written (the folder is missing, the disk is full)
struct ImageWriteError : ImageFileError {
  using ImageFileError::ImageFileError;
};

// how hard libpng compresses: small files, or fast writing (a few times faster, larger
// files: for frames kept only until they are encoded)
enum class PngCompression { small, fast };

// written atomically (temp file, then rename); alpha dropped (rendered frames are opaque);
// throws ImageWriteError naming the file
void write_png(const Image& image, const std::string& path, PngCompression compression = PngCompression::small);

// the largest width or height read_png accepts, checked before the pixels are allocated
inline constexpr unsigned kMaxPngSide = 16384;

// any PNG colour type or depth, converted to RGBA8; throws ImageFileError naming the file
Image read_png(const std::string& path);

}  // namespace render
