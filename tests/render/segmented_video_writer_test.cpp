// A video written in segments and joined (segmented_video_writer.h, video_join.h): the
// frame count, a decodable result, and the same bytes when the writer is killed and goes
// on from its kept frames, wherever the kill falls.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "render/segmented_video_writer.h"
#include "render/video_probe.h"

namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 23, kPerSegment = 5;
const render::VideoSettings kSettings{64, 48, 5, 23, "ultrafast"};

// a bright square walking across a gradient: every frame differs from the last
render::Image frame(int k) {
  render::Image image(64, 48);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const bool square = x >= 2 * k && x < 2 * k + 12 && y >= 10 && y < 22;
      p[0] = square ? 250 : std::uint8_t(4 * x);
      p[1] = square ? 240 : std::uint8_t(5 * y);
      p[2] = std::uint8_t(7 * k);
    }
  return image;
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bucketdem_segmented_video_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// the uninterrupted video's bytes
std::string whole_video() {
  const fs::path dir = fresh_dir("whole");
  render::SegmentedVideoWriter video(dir / "dig.mp4", dir / ".video", kSettings, kPerSegment);
  for (int k = 0; k < kFrames; ++k) video.push(frame(k));
  video.finish();
  return bytes_of(dir / "dig.mp4");
}

}  // namespace

TEST(SegmentedVideoWriter, JoinsSegmentsIntoOneVideoOfEveryFrameAndRemovesItsWorkFolder) {
  const fs::path dir = fresh_dir("count");
  {
    render::SegmentedVideoWriter video(dir / "dig.mp4", dir / ".video", kSettings, kPerSegment);
    for (int k = 0; k < kFrames; ++k) {
      video.push(frame(k));
      // the closed segments are complete files; the frames are kept as PNG (but a
      // segment's last) until a checkpoint comes after their segment
      if (k == 12) {
        EXPECT_EQ(render::probe_video((dir / ".video/dig-0001.mp4").string()).frames, kPerSegment);
        EXPECT_TRUE(fs::exists(dir / ".video/dig-000012.png"));
        EXPECT_TRUE(fs::exists(dir / ".video/dig-000005.png"));
        EXPECT_FALSE(fs::exists(dir / ".video/dig-000009.png"));
        video.checkpoint();
        EXPECT_FALSE(fs::exists(dir / ".video/dig-000005.png"));
        EXPECT_TRUE(fs::exists(dir / ".video/dig-000010.png"));
      }
    }
    EXPECT_EQ(video.frames_written(), kFrames);
    video.finish();
  }
  const render::VideoProbe probe = render::probe_video((dir / "dig.mp4").string());
  EXPECT_EQ(probe.frames, kFrames);
  EXPECT_EQ(probe.width_px, 64);
  EXPECT_NEAR(probe.fps, 5.0, 1e-9);
  EXPECT_FALSE(fs::exists(dir / ".video"));
  EXPECT_EQ(bytes_of(dir / "dig.mp4"), whole_video());  // the same frames, the same bytes
}

TEST(SegmentedVideoWriter, GoesOnAfterAKillWithTheUninterruptedVideosBytes) {
  const std::string whole = whole_video();
  // checkpoints after 3 frames and after `pushed` frames, killed after `killed` (frames
  // drawn past the checkpoint, segments closed past it)
  const std::vector<std::pair<int, int>> kills{{13, 13}, {13, 17}, {10, 10}, {10, 21}, {4, 12}, {14, 16}};
  for (const auto& [pushed, killed] : kills) {
    const fs::path dir = fresh_dir("resume");
    {
      render::SegmentedVideoWriter first(dir / "dig.mp4", dir / ".video", kSettings, kPerSegment);
      for (int k = 0; k < killed; ++k) {
        if (k == 3 || k == pushed) first.checkpoint();
        first.push(frame(k));
      }
      if (killed == pushed) first.checkpoint();
    }  // no finish(): as after a kill
    EXPECT_FALSE(fs::exists(dir / "dig.mp4"));
    render::SegmentedVideoWriter resumed(dir / "dig.mp4", dir / ".video", kSettings, kPerSegment, pushed);
    EXPECT_EQ(resumed.frames_written(), pushed);
    for (int k = pushed; k < killed; ++k) {  // drawn after the checkpoint: dropped
      char name[32];
      std::snprintf(name, sizeof name, "dig-%06d.png", k);
      EXPECT_FALSE(fs::exists(dir / ".video" / name)) << name;
    }
    EXPECT_FALSE(fs::exists(dir / ".video/dig-0004.mp4"));
    for (int k = pushed; k < kFrames; ++k) resumed.push(frame(k));
    resumed.finish();
    EXPECT_EQ(bytes_of(dir / "dig.mp4"), whole) << "checkpoint after " << pushed << " frames, killed after " << killed;
    EXPECT_EQ(render::probe_video((dir / "dig.mp4").string()).frames, kFrames);
  }
}

TEST(SegmentedVideoWriter, RefusesToGoOnWhenItsKeptFramesAreGone) {
  const fs::path dir = fresh_dir("missing");
  {
    render::SegmentedVideoWriter first(dir / "dig.mp4", dir / ".video", kSettings, kPerSegment);
    for (int k = 0; k < 8; ++k) first.push(frame(k));
  }
  fs::remove(dir / ".video/dig-000006.png");
  EXPECT_THROW(render::SegmentedVideoWriter(dir / "dig.mp4", dir / ".video", kSettings, kPerSegment, 8),
               render::VideoError);
  fs::remove_all(dir / ".video");
  EXPECT_THROW(render::SegmentedVideoWriter(dir / "dig.mp4", dir / ".video", kSettings, kPerSegment, 8),
               render::VideoError);
}
