#include "render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdio>
#include <filesystem>

#include "render/av_error.h"

namespace render {

struct VideoWriter::Impl {
  std::string path, temp_path;
  VideoSettings settings;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  int scaler_source_w = 0, scaler_source_h = 0;
  int frames = 0;
  bool finished = false;

  ~Impl() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // sends a frame (nullptr: flush) and writes every packet the encoder has ready
  void encode(AVFrame* input) {
    int rc = avcodec_send_frame(codec, input);
    if (rc < 0) throw VideoError("H.264 encoder refused a frame: " + av_error(rc));
    while ((rc = avcodec_receive_packet(codec, packet)) >= 0) {
      // a frame lasts 1/fps: without a duration the MP4 edit list drops the last frame
      if (packet->duration == 0) packet->duration = 1;
      // the muxer picked its own time base in avformat_write_header: rescale every packet
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format, packet);
      if (rc < 0) throw VideoError("cannot write video packet to " + path + ": " + av_error(rc));
    }
    if (rc != AVERROR(EAGAIN) && rc != AVERROR_EOF) throw VideoError("H.264 encoder failed: " + av_error(rc));
  }
};

VideoWriter::VideoWriter(const std::string& path, const VideoSettings& settings) : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.path = path;
  v.temp_path = path + ".tmp.mp4";  // muxer is picked by the extension
  v.settings = settings;
  v.settings.width_px &= ~1;
  v.settings.height_px &= ~1;
  if (v.settings.width_px < 2 || v.settings.height_px < 2 || settings.fps < 1)
    throw VideoError("video size and frame rate must be positive");

  // x264 prints a dozen lines of statistics per video at the default level (info): keep
  // warnings and errors only, unless the program chose a level itself
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) throw VideoError("FFmpeg has no libx264 encoder (Debian: libavcodec59 with x264)");
  int rc = avformat_alloc_output_context2(&v.format, nullptr, "mp4", v.temp_path.c_str());
  if (rc < 0) throw VideoError("cannot create MP4 container: " + av_error(rc));
  v.format->flags |= AVFMT_FLAG_BITEXACT;  // no "Lavf" version string in the file
  v.stream = avformat_new_stream(v.format, nullptr);
  v.codec = avcodec_alloc_context3(h264);
  v.codec->width = v.settings.width_px;
  v.codec->height = v.settings.height_px;
  v.codec->time_base = AVRational{1, settings.fps};
  v.codec->framerate = AVRational{settings.fps, 1};
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  v.codec->gop_size = 2 * settings.fps;
  v.codec->thread_count = kVideoEncoderThreads;
  // tag what sws_scale produces: BT.709 primaries/matrix/transfer, limited (TV) range
  v.codec->color_range = AVCOL_RANGE_MPEG;
  v.codec->colorspace = AVCOL_SPC_BT709;
  v.codec->color_primaries = AVCOL_PRI_BT709;
  v.codec->color_trc = AVCOL_TRC_BT709;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(v.codec->priv_data, "preset", settings.preset.c_str(), 0);
  av_opt_set(v.codec->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
  rc = avcodec_open2(v.codec, h264, nullptr);
  if (rc < 0) throw VideoError("cannot open libx264: " + av_error(rc));
  avcodec_parameters_from_context(v.stream->codecpar, v.codec);
  v.stream->time_base = v.codec->time_base;
  rc = avio_open(&v.format->pb, v.temp_path.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) throw VideoError("cannot open " + v.temp_path + ": " + av_error(rc));
  rc = avformat_write_header(v.format, nullptr);
  if (rc < 0) throw VideoError("cannot write MP4 header: " + av_error(rc));

  v.frame = av_frame_alloc();
  v.frame->format = AV_PIX_FMT_YUV420P;
  v.frame->width = v.settings.width_px;
  v.frame->height = v.settings.height_px;
  v.frame->color_range = AVCOL_RANGE_MPEG;
  v.frame->colorspace = AVCOL_SPC_BT709;
  if (av_frame_get_buffer(v.frame, 0) < 0) throw VideoError("out of memory for a video frame");
  v.packet = av_packet_alloc();
}

VideoWriter::~VideoWriter() {
  try {
    finish();
  } catch (const VideoError& e) {
    std::fprintf(stderr, "bucketdem: video %s: %s\n", impl_->path.c_str(), e.what());
  }
}

bool VideoWriter::due(double simulated_time_s) const {
  return simulated_time_s + 1e-9 >= double(impl_->frames) / impl_->settings.fps;
}

void VideoWriter::push(const Image& image) {
  Impl& v = *impl_;
  if (v.finished) throw VideoError("video " + v.path + " is already finished");
  if (!v.scaler || v.scaler_source_w != image.width || v.scaler_source_h != image.height) {
    sws_freeContext(v.scaler);
    v.scaler = sws_getContext(image.width, image.height, AV_PIX_FMT_RGBA, v.settings.width_px, v.settings.height_px,
                              AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr,
                              nullptr, nullptr);
    if (!v.scaler) throw VideoError("no colour converter for " + std::to_string(image.width) + " x " +
                                    std::to_string(image.height));
    // RGB (full range) in, BT.709 limited range out
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(v.scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    v.scaler_source_w = image.width;
    v.scaler_source_h = image.height;
  }
  if (av_frame_make_writable(v.frame) < 0) throw VideoError("video frame not writable");
  // rows are stored bottom-up: start at the top row and walk memory backwards
  const int stride = image.width * 4;
  const std::uint8_t* top_row = image.rgba.data() + std::size_t(image.height - 1) * stride;
  const std::uint8_t* source[1] = {top_row};
  const int source_stride[1] = {-stride};
  sws_scale(v.scaler, source, source_stride, 0, image.height, v.frame->data, v.frame->linesize);
  v.frame->pts = v.frames++;
  v.encode(v.frame);
}

void VideoWriter::finish() {
  Impl& v = *impl_;
  if (v.finished) return;
  v.finished = true;
  v.encode(nullptr);
  const int rc = av_write_trailer(v.format);
  avio_closep(&v.format->pb);
  if (rc < 0) throw VideoError("cannot finish " + v.path + ": " + av_error(rc));
  std::error_code error;
  std::filesystem::rename(v.temp_path, v.path, error);
  if (error) throw VideoError("cannot move " + v.temp_path + " to " + v.path + ": " + error.message());
}

int VideoWriter::frames_written() const { return impl_->frames; }
int VideoWriter::width_px() const { return impl_->settings.width_px; }
int VideoWriter::height_px() const { return impl_->settings.height_px; }

}  // namespace render
