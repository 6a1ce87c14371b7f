// Prints the number of frames that decoding an MP4 gives (render::probe_video), for the
// shell tests: `video_frames FILE`. Exit 1 where the file is no readable video.
#include <cstdio>

#include "render/video_probe.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: video_frames FILE.mp4\n");
    return 2;
  }
  try {
    std::printf("%d\n", render::probe_video(argv[1]).frames);
    return 0;
  } catch (const render::VideoError& e) {
    std::fprintf(stderr, "video_frames: %s\n", e.what());
    return 1;
  }
}
