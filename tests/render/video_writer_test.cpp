// An MP4 written frame by frame and read back with libavformat / libavcodec.
#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <filesystem>
#include <vector>

#include "render/video_writer.h"
#include "render_test_support.h"
#include "test_scenes.h"

namespace {

struct DecodedVideo {
  int frames = 0, width = 0, height = 0;
  AVColorSpace colour_space = AVCOL_SPC_UNSPECIFIED;
  AVColorRange colour_range = AVCOL_RANGE_UNSPECIFIED;
  std::vector<std::vector<std::uint8_t>> luma;  // Y plane of each frame
};

DecodedVideo decode(const std::string& path) {
  DecodedVideo out;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return out;
  avformat_find_stream_info(format, nullptr);
  const int stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const AVCodec* decoder = avcodec_find_decoder(format->streams[stream]->codecpar->codec_id);
  AVCodecContext* codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(codec, format->streams[stream]->codecpar);
  codec->thread_count = 1;
  avcodec_open2(codec, decoder, nullptr);
  out.colour_space = format->streams[stream]->codecpar->color_space;
  out.colour_range = format->streams[stream]->codecpar->color_range;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(codec, frame) >= 0) {
      ++out.frames;
      out.width = frame->width, out.height = frame->height;
      std::vector<std::uint8_t> y;
      for (int row = 0; row < frame->height; ++row)
        y.insert(y.end(), frame->data[0] + row * frame->linesize[0], frame->data[0] + row * frame->linesize[0] + frame->width);
      out.luma.push_back(std::move(y));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == stream) {
      while (avcodec_send_packet(codec, packet) == AVERROR(EAGAIN)) drain();  // decoder full: empty it, resend
      drain();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(codec, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  return out;
}

}  // namespace

TEST(VideoWriter, WritesDecodableH264WithEvenSizeAndMovingContent) {
  const std::string path = (std::filesystem::temp_directory_path() / "bucketdem_render_test.mp4").string();
  render::FrameScene scene = render_test::small_pile_scene();
  render::RenderSettings s = render_test::small_settings();
  s.width_px = 241, s.height_px = 181;  // odd on purpose: the video rounds down to 240 x 180
  s.plot = render::PlotPlacement::bottom;
  s.shadows = false;
  render::Image last;
  {
    render::VideoWriter video(path, {s.width_px, s.height_px, 10, 23, "ultrafast"});
    // one second of simulated time, stepped finely: frames only when due (10 fps -> 10 frames)
    for (int step = 0; step < 100; ++step) {
      const double t = 0.0101 * step;
      if (!video.due(t)) continue;
      scene.time_s = t;
      scene.tools[0].pose.position_m.x() = -0.12 + 0.05 * t;
      last = render_test::renderer().render(scene, s);
      video.push(last);
    }
    EXPECT_EQ(video.frames_written(), 10);
    EXPECT_EQ(video.width_px(), 240);
  }
  const DecodedVideo v = decode(path);
  EXPECT_EQ(v.frames, 10);
  EXPECT_EQ(v.width, 240);
  EXPECT_EQ(v.height, 180);
  EXPECT_EQ(v.colour_space, AVCOL_SPC_BT709);
  EXPECT_EQ(v.colour_range, AVCOL_RANGE_MPEG);
  ASSERT_EQ(v.luma.size(), 10u);
  long changed = 0;
  for (std::size_t i = 0; i < v.luma[0].size(); ++i) changed += std::abs(v.luma[0][i] - v.luma[9][i]) > 16;
  EXPECT_GT(changed, 200) << "the bucket moved 4.5 cm, the plot grew: frames must differ";
  // BT.709 limited range, not flipped: mean luma of the top and bottom bands matches
  // 16 + 219 * (0.2126 R + 0.7152 G + 0.0722 B) / 255 of the rendered image's same rows
  for (const auto& [y0, y1] : {std::pair{0, 30}, std::pair{150, 180}}) {
    double expected = 0.0, decoded = 0.0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < 240; ++x) {
        const render::Rgba8 p = last.at(x, y);
        expected += 16.0 + 219.0 * (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
        decoded += v.luma[9][std::size_t(y) * 240 + x];
      }
    const double n = (y1 - y0) * 240.0;
    EXPECT_NEAR(decoded / n, expected / n, 3.0) << "rows " << y0 << ".." << y1;
  }
  if (!::testing::Test::HasFailure()) std::filesystem::remove(path);
}
