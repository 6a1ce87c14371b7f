// libpng's simplified API (png_image) does the format conversions for us.
#include "render/png_io.h"

#include <png.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace render {

void write_png(const Image& image, const std::string& path, PngCompression compression) {
  // png_image wants top-down RGB; a negative row stride reads our bottom-up rows in order
  std::vector<std::uint8_t> rgb(std::size_t(image.width) * image.height * 3);
  for (std::size_t i = 0, j = 0; i < image.rgba.size(); i += 4, j += 3) {
    rgb[j] = image.rgba[i];
    rgb[j + 1] = image.rgba[i + 1];
    rgb[j + 2] = image.rgba[i + 2];
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (compression == PngCompression::fast) png.flags |= PNG_IMAGE_FLAG_FAST;
  const std::string temp = path + ".tmp";
  const png_int_32 stride = -png_int_32(image.width * 3);
  if (!png_image_write_to_file(&png, temp.c_str(), 0, rgb.data(), stride, nullptr)) {
    std::remove(temp.c_str());
    throw ImageWriteError("cannot write PNG " + path + ": " + png.message);
  }
  std::error_code error;
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::remove(temp.c_str());  // no PATH.tmp left behind (PATH a folder, say)
    throw ImageWriteError("cannot write PNG " + path + ": " + error.message());
  }
}

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw ImageFileError("cannot read PNG " + path + ": " + png.message);
  if (png.width > kMaxPngSide || png.height > kMaxPngSide) {
    png_image_free(&png);
    throw ImageFileError("cannot read PNG " + path + ": its header claims " + std::to_string(png.width) + " x " +
                         std::to_string(png.height) + " pixels; at most " + std::to_string(kMaxPngSide) +
                         " per side are read");
  }
  // a 16-bit file without gAMA or sRGB chunks is taken as sRGB, like an 8-bit one: its
  // 8-bit reading is then its pixels' top byte, not a conversion from linear light
  // (a 16-bit copy of an 8-bit image reads back as the image)
  png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
  png.format = PNG_FORMAT_RGBA;
  Image image(int(png.width), int(png.height));
  const png_int_32 stride = -png_int_32(png.width * 4);  // bottom-up storage
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), stride, nullptr)) {
    png_image_free(&png);
    throw ImageFileError("cannot read PNG " + path + ": " + png.message);
  }
  return image;
}

}  // namespace render
