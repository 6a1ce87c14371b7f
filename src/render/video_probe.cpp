#include "render/video_probe.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <memory>

namespace render {

namespace {

struct FormatCloser {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
struct CodecFreer {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct PacketFreer {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct FrameFreer {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};

}  // namespace

VideoProbe probe_video(const std::string& path) {
  AVFormatContext* raw = nullptr;
  if (avformat_open_input(&raw, path.c_str(), nullptr, nullptr) < 0) throw VideoError("cannot open video " + path);
  const std::unique_ptr<AVFormatContext, FormatCloser> format(raw);
  if (avformat_find_stream_info(format.get(), nullptr) < 0) throw VideoError("no stream information in " + path);
  const int stream = av_find_best_stream(format.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (stream < 0) throw VideoError("no video stream in " + path);
  const AVStream& s = *format->streams[stream];
  const AVCodec* decoder = avcodec_find_decoder(s.codecpar->codec_id);
  if (!decoder) throw VideoError("no decoder for the video of " + path);
  const std::unique_ptr<AVCodecContext, CodecFreer> codec(avcodec_alloc_context3(decoder));
  avcodec_parameters_to_context(codec.get(), s.codecpar);
  codec->thread_count = 1;
  if (avcodec_open2(codec.get(), decoder, nullptr) < 0) throw VideoError("cannot open the decoder for " + path);

  VideoProbe probe;
  probe.width_px = s.codecpar->width;
  probe.height_px = s.codecpar->height;
  probe.fps = s.avg_frame_rate.den ? av_q2d(s.avg_frame_rate) : 0.0;
  const std::unique_ptr<AVPacket, PacketFreer> packet(av_packet_alloc());
  const std::unique_ptr<AVFrame, FrameFreer> frame(av_frame_alloc());
  auto drain = [&] {
    while (avcodec_receive_frame(codec.get(), frame.get()) >= 0) ++probe.frames;
  };
  while (av_read_frame(format.get(), packet.get()) >= 0) {
    if (packet->stream_index == stream) {
      while (avcodec_send_packet(codec.get(), packet.get()) == AVERROR(EAGAIN)) drain();  // decoder full
      drain();
    }
    av_packet_unref(packet.get());
  }
  avcodec_send_packet(codec.get(), nullptr);  // flush the frames still inside the decoder
  drain();
  return probe;
}

}  // namespace render
