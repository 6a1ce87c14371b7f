// PNG round trip and the Figure-10 montage.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "render/annotations.h"
#include "render/montage.h"
#include "render/png_io.h"
#include "render_test_support.h"
#include "test_scenes.h"

TEST(Png, RoundTripKeepsPixelsAndOrientation) {
  render::Image image(5, 3, {10, 20, 30, 255});
  image.pixel(0, 0)[0] = 200;  // top left
  const std::string path = (std::filesystem::temp_directory_path() / "bucketdem_png_test.png").string();
  render::write_png(image, path);
  const render::Image back = render::read_png(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_THROW(render::read_png(path + ".missing"), render::ImageFileError);
  std::filesystem::remove(path);
}

// A PNG whose header claims a huge image is refused before its pixels are allocated
// (100000 x 100000 RGBA8 would be 40 GB)
TEST(Png, AHeaderClaimingAHugeImageIsRefusedBeforeAllocating) {
  const auto chunk = [](const std::string& type, const std::string& data) {
    std::string out;
    for (int shift = 24; shift >= 0; shift -= 8) out += char((data.size() >> shift) & 0xff);
    const std::string body = type + data;
    out += body;
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
    for (int shift = 24; shift >= 0; shift -= 8) out += char((crc >> shift) & 0xff);
    return out;
  };
  const std::string side = {char(0x00), char(0x01), char(0x86), char(0xa0)};  // 100000
  const std::string header = side + side + std::string{8, 2, 0, 0, 0};          // 8-bit RGB
  const std::string path = (std::filesystem::temp_directory_path() / "bucketdem_huge_png_test.png").string();
  std::ofstream(path, std::ios::binary) << "\x89PNG\r\n\x1a\n" + chunk("IHDR", header) + chunk("IDAT", "x") + chunk("IEND", "");
  try {
    render::read_png(path);
    ADD_FAILURE() << "a 100000 x 100000 PNG was read";
  } catch (const render::ImageFileError& e) {
    EXPECT_NE(std::string(e.what()).find("100000 x 100000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Montage, PlacesPanelsInAGrid) {
  std::vector<render::Image> panels;
  for (int i = 0; i < 6; ++i) panels.emplace_back(40, 30, render::Rgba8{std::uint8_t(40 * i), 0, 0, 255});
  const render::Image m = render::montage(panels, {.columns = 2, .gap_px = 4, .background = {255, 255, 255, 255}});
  EXPECT_EQ(m.width, 2 * 40 + 3 * 4);
  EXPECT_EQ(m.height, 3 * 30 + 4 * 4);
  EXPECT_EQ(m.at(4 + 40 + 4 + 10, 4 + 10)[0], 40);             // panel 1: top right
  EXPECT_EQ(m.at(4 + 10, 4 + 2 * (30 + 4) + 10)[0], 160);      // panel 4: bottom left
  EXPECT_EQ(m.at(2, 2)[1], 255);                               // gap
}

TEST(Annotations, TimeStampHasOneDecimalLikeTheFigure) {
  EXPECT_EQ(render::time_stamp_text(8.8), "T = 8.8 s");
  EXPECT_EQ(render::time_stamp_text(0.0), "T = 0.0 s");
  EXPECT_EQ(render::time_stamp_text(22.04), "T = 22.0 s");
}

TEST(Font, MissingFontFailsClearly) {
  render::FrameScene scene = render_test::small_pile_scene();
  render::RenderSettings s = render_test::small_settings();
  s.font_path = "/nonexistent/DejaVuSans.ttf";
  try {
    render_test::renderer().render(scene, s);
    FAIL() << "rendered without a font";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos) << e.what();
  }
}
