#include "render/video_join.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
}

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "render/av_error.h"

namespace render {

namespace {

// one part, open for reading, and its only video stream
struct InputPart {
  AVFormatContext* format = nullptr;
  AVStream* stream = nullptr;

  explicit InputPart(const std::filesystem::path& path) {
    const int rc = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
    if (rc < 0) throw VideoError("cannot open video part " + path.string() + ": " + av_error(rc));
    const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0 || format->nb_streams != 1) throw VideoError("video part " + path.string() + " has no single video stream");
    stream = format->streams[index];
  }
  ~InputPart() { avformat_close_input(&format); }
  InputPart(const InputPart&) = delete;
  InputPart& operator=(const InputPart&) = delete;
};

struct OutputFile {
  AVFormatContext* format = nullptr;
  AVPacket* packet = av_packet_alloc();

  ~OutputFile() {
    av_packet_free(&packet);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

// the output's one stream with the first part's codec parameters, and its header written
AVStream* start_output(OutputFile& out, const InputPart& first, const std::string& temp) {
  int rc = avformat_alloc_output_context2(&out.format, nullptr, "mp4", temp.c_str());
  if (rc < 0) throw VideoError("cannot create MP4 container: " + av_error(rc));
  out.format->flags |= AVFMT_FLAG_BITEXACT;  // no "Lavf" version string in the file
  AVStream* stream = avformat_new_stream(out.format, nullptr);
  if (!stream || avcodec_parameters_copy(stream->codecpar, first.stream->codecpar) < 0)
    throw VideoError("out of memory for a video stream");
  stream->codecpar->codec_tag = 0;  // the muxer's own tag for H.264
  stream->time_base = first.stream->time_base;
  rc = avio_open(&out.format->pb, temp.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) throw VideoError("cannot open " + temp + ": " + av_error(rc));
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);  // index first: playable while downloading
  rc = avformat_write_header(out.format, &options);
  av_dict_free(&options);
  if (rc < 0) throw VideoError("cannot write MP4 header: " + av_error(rc));
  return stream;
}

// where the parts copied so far stop: their last frame's end (presentation) and their last
// packet's decoding time and duration (output time base)
struct JoinedEnd {
  std::int64_t presentation = 0, last_dts = 0, last_duration = 0;
  bool any = false;
};

// copies every packet of part; the first part's timestamps as they are, a later part's
// shifted so that its first frame (its key frame, first in decoding order too) shows where
// the parts before stop. Decoding times run on without a gap (a short last part has a
// shorter decoding delay than a whole one); a part whose frames would be decoded after
// they show (a longer delay: other settings) is refused.
void copy_part(OutputFile& out, AVStream* out_stream, InputPart& part, JoinedEnd& end, const std::filesystem::path& path) {
  std::optional<std::int64_t> shift;
  std::int64_t part_end = end.presentation;
  AVPacket* packet = out.packet;
  int rc = 0;
  while ((rc = av_read_frame(part.format, packet)) >= 0) {
    if (packet->stream_index != part.stream->index) {
      av_packet_unref(packet);
      continue;
    }
    av_packet_rescale_ts(packet, part.stream->time_base, out_stream->time_base);
    if (!shift) shift = end.any ? end.presentation - packet->pts : 0;
    packet->pts += *shift;
    if (end.any) packet->dts = end.last_dts + end.last_duration;
    if (packet->dts > packet->pts)
      throw VideoError("video part " + path.string() + " has a longer decoding delay than the parts before it");
    end = {end.presentation, packet->dts, packet->duration, true};
    part_end = std::max(part_end, packet->pts + packet->duration);
    packet->pos = -1;
    packet->stream_index = out_stream->index;
    rc = av_interleaved_write_frame(out.format, packet);  // takes the packet's data
    if (rc < 0) throw VideoError("cannot write video packet from " + path.string() + ": " + av_error(rc));
  }
  if (rc != AVERROR_EOF) throw VideoError("cannot read video part " + path.string() + ": " + av_error(rc));
  end.presentation = part_end;
}

}  // namespace

void join_videos(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& output) {
  if (parts.empty()) throw VideoError("no video parts to join into " + output.string());
  const std::string temp = output.string() + ".tmp.mp4";  // the muxer is picked by the extension
  try {
    OutputFile out;
    AVStream* stream = nullptr;
    JoinedEnd end;
    for (const std::filesystem::path& path : parts) {
      InputPart part(path);
      if (!stream) stream = start_output(out, part, temp);
      copy_part(out, stream, part, end, path);
    }
    const int rc = av_write_trailer(out.format);
    if (rc < 0) throw VideoError("cannot finish " + output.string() + ": " + av_error(rc));
  } catch (const VideoError&) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);  // no half-written file left behind
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temp, output, error);
  if (error) throw VideoError("cannot move " + temp + " to " + output.string() + ": " + error.message());
}

}  // namespace render
