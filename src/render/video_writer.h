// MP4 (H.264, yuv420p, BT.709 limited range) written frame by frame through
// libavformat / libavcodec / libswscale. The same frames and settings give the same bytes
// on any machine: x264 runs on a fixed number of threads (its output depends on that
// number) and the container holds no creation time nor library versions.
//
//   render::VideoWriter video("dig.mp4", {.width_px = 1280, .height_px = 720, .fps = 30});
//   while (running) if (video.due(t_s)) video.push(renderer.render(frame(t_s), settings));
//   video.finish();  // or let the destructor do it
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "render/image.h"

namespace render {

struct VideoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct VideoSettings {
  int width_px = 1280;   // rounded down to even (yuv420p needs even sizes)
  int height_px = 720;
  int fps = 30;
  int crf = 20;          // x264 constant rate factor: lower is better and larger
  std::string preset = "veryfast";
};

// x264's threads, fixed rather than one per core: its output depends on their number
inline constexpr int kVideoEncoderThreads = 4;

class VideoWriter {
 public:
  // opens the file and the encoder; throws VideoError (e.g. no libx264)
  VideoWriter(const std::string& path, const VideoSettings& settings);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // true once simulated time has passed the next frame's time (one frame per 1/fps)
  bool due(double simulated_time_s) const;
  // encodes one frame; the image is scaled to the video size if it differs
  void push(const Image& frame);
  // flushes the encoder and writes the trailer; idempotent
  void finish();

  int frames_written() const;
  int width_px() const;
  int height_px() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
