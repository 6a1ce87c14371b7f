// A video written in closed segments, so that a run killed at any moment can go on with
// its video and end with the bytes of an uninterrupted run. Segments of a fixed number of
// frames are complete MP4 files in a working folder (DIR/.video/dig-0007.mp4); the frames
// are also kept there as PNG (dig-000178.png) until a checkpoint is taken after their
// segment closed (checkpoint()): a resume from the last checkpoint needs those of the
// segment open at that checkpoint only. finish() joins the segments into the video (stream
// copy, video_join.h) and empties the folder. A writer built with the number of frames
// pushed when a checkpoint was taken drops what came after it and encodes the open
// segment's kept frames again: the encoder is deterministic (video_writer.h), so its
// segments are the uninterrupted run's.
//
//   render::SegmentedVideoWriter video("out/dig.mp4", "out/.video", settings, 25);
//   video.push(frame); ...; video.checkpoint() after each checkpoint; video.finish();  // out/dig.mp4; out/.video removed if empty
//   // on resume, from a checkpoint taken after n frames:
//   render::SegmentedVideoWriter again("out/dig.mp4", "out/.video", settings, 25, n);
#pragma once

#include <filesystem>
#include <memory>

#include "render/image.h"
#include "render/video_writer.h"

namespace render {

class SegmentedVideoWriter {
 public:
  // frames_pushed 0: a new video (this video's files left in work_dir are removed). Else the
  // video goes on after its first frames_pushed frames, written by a writer with the same
  // path, work_dir, settings and frames_per_segment: later segments and frames are removed
  // and the open segment's frames encoded again. Throws VideoError where a segment or frame
  // it needs is missing (the work folder was removed, say).
  SegmentedVideoWriter(std::filesystem::path path, std::filesystem::path work_dir, const VideoSettings& settings,
                       int frames_per_segment, int frames_pushed = 0);
  // without finish() the work folder stays as it is, for a later writer to go on from
  ~SegmentedVideoWriter();
  SegmentedVideoWriter(const SegmentedVideoWriter&) = delete;
  SegmentedVideoWriter& operator=(const SegmentedVideoWriter&) = delete;

  // encodes one frame (kept as PNG, but the last of a segment, which is in the segment's
  // file once this returns)
  void push(const Image& frame);
  // a checkpoint now holds frames_written(): the kept frames of the segments closed before
  // it are removed, as no resume from it (or a later one) needs them
  void checkpoint();
  // closes the open segment, joins every segment into the video and removes them (the work
  // folder too once empty); nothing is written if no frame was pushed; idempotent
  void finish();

  int frames_written() const { return frames_; }
  std::filesystem::path path() const { return path_; }

 private:
  std::filesystem::path segment_path(int segment) const;
  std::filesystem::path frame_path(int frame) const;
  void remove_files_after(int frames_pushed);
  void open_segment();
  void close_segment();

  std::filesystem::path path_, work_dir_;
  std::string stem_;
  VideoSettings settings_;
  int frames_per_segment_ = 1;
  int frames_ = 0;
  int first_kept_frame_ = 0;  // the frames before it are removed
  std::unique_ptr<VideoWriter> segment_;  // the open segment's encoder
  bool finished_ = false;
};

}  // namespace render
