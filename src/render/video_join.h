// MP4 files of one encoder's settings joined end to end into one MP4 by remuxing through
// libavformat (stream copy: no decoding, no re-encoding), each part's timestamps shifted by
// the parts before it. The parts must share the codec's parameters (SPS/PPS): the output
// keeps the first part's. The result's moov atom comes first (+faststart) and it holds no
// creation time nor library versions, so the same parts give the same bytes.
//
//   render::join_videos({".video/dig-0000.mp4", ".video/dig-0001.mp4"}, "dig.mp4");
#pragma once

#include <filesystem>
#include <vector>

#include "render/video_writer.h"

namespace render {

// writes output (through a temp file, then rename); throws VideoError naming the part
// that cannot be read or the output that cannot be written
void join_videos(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& output);

}  // namespace render
