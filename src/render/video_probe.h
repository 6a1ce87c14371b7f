// Reads an MP4 back through libavformat / libavcodec and counts what it holds:
// for checking what VideoWriter wrote (tests, `bucketdem render`), not for playback.
#pragma once

#include <string>

#include "render/video_writer.h"

namespace render {

struct VideoProbe {
  int frames = 0;                // decoded, not the container's claim
  int width_px = 0, height_px = 0;
  double fps = 0.0;              // the stream's average frame rate
};

// decodes every frame; throws VideoError if the file cannot be opened or has no video
VideoProbe probe_video(const std::string& path);

}  // namespace render
