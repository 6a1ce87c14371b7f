// PNG reading and writing at their edges: 16-bit files, a path that cannot take the file.
#include "render/png_io.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace render {
namespace {

std::filesystem::path temp_folder(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("bucketdem_png_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void append_chunk(std::string& png, const std::string& type, const std::string& data) {
  const auto be32 = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) png.push_back(static_cast<char>((v >> shift) & 0xff));
  };
  be32(static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  png += body;
  be32(static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

// the image as a 16-bit RGBA PNG without gamma chunks, each 8-bit value v stored as v * 257
// (what an image editor writes when it saves a copy at 16 bits)
std::string sixteen_bit_copy(const Image& image) {
  std::string raw;
  for (int row = image.height - 1; row >= 0; --row) {  // PNG rows top first, Image rows bottom first
    raw.push_back('\0');                                // filter: none
    for (int x = 0; x < image.width * 4; ++x) {
      const std::uint8_t v = image.rgba[(std::size_t(row) * image.width * 4) + x];
      raw.push_back(static_cast<char>(v));  // v * 257: the same byte twice
      raw.push_back(static_cast<char>(v));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(size, '\0');
  compress(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
           static_cast<uLong>(raw.size()));
  packed.resize(size);
  std::string header;
  for (const int v : {image.width, image.height})
    for (int shift = 24; shift >= 0; shift -= 8) header.push_back(static_cast<char>((v >> shift) & 0xff));
  header += std::string{16, 6, 0, 0, 0};  // 16 bits, RGBA, deflate, no filter method, no interlace
  std::string png = "\x89PNG\r\n\x1a\n";
  append_chunk(png, "IHDR", header);
  append_chunk(png, "IDAT", packed);
  append_chunk(png, "IEND", "");
  return png;
}

TEST(PngIo, ASixteenBitCopyReadsAsTheSamePixels) {
  const auto dir = temp_folder("sixteen");
  Image image(7, 5);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 255 : i * 37);
  write_png(image, (dir / "eight.png").string());
  std::ofstream(dir / "sixteen.png", std::ios::binary) << sixteen_bit_copy(image);
  const Image eight = read_png((dir / "eight.png").string());
  const Image sixteen = read_png((dir / "sixteen.png").string());
  ASSERT_EQ(sixteen.width, image.width);
  ASSERT_EQ(sixteen.height, image.height);
  EXPECT_EQ(eight.rgba, image.rgba);
  EXPECT_EQ(sixteen.rgba, image.rgba) << "a 16-bit copy was read as linear light and converted";
  std::filesystem::remove_all(dir);
}

TEST(PngIo, AFailedWriteLeavesNoTemporaryFile) {
  const auto dir = temp_folder("failed_write");
  std::filesystem::create_directory(dir / "taken");  // a folder where the file should go
  EXPECT_THROW(write_png(Image(4, 4), (dir / "taken").string()), ImageWriteError);
  EXPECT_FALSE(std::filesystem::exists(dir / "taken.tmp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace render
