#include "render/segmented_video_writer.h"

#include <cstdio>
#include <string>
#include <vector>

#include "render/png_io.h"
#include "render/video_join.h"

namespace render {

namespace {

// NAME's number and extension when NAME is STEM-DIGITS.EXT (a segment or a frame), else -1
long long numbered_file(const std::string& name, const std::string& stem, std::string& extension) {
  if (name.rfind(stem + "-", 0) != 0) return -1;
  const std::size_t start = stem.size() + 1, dot = name.find('.', start);
  if (dot == std::string::npos || dot == start || dot - start > 12) return -1;
  for (std::size_t i = start; i < dot; ++i)
    if (name[i] < '0' || name[i] > '9') return -1;
  extension = name.substr(dot);
  return std::stoll(name.substr(start, dot - start));
}

bool is_this_videos(const std::string& name, const std::string& stem) { return name.rfind(stem + "-", 0) == 0; }

void remove_file(const std::filesystem::path& file) {
  std::error_code error;
  std::filesystem::remove(file, error);
  if (error) throw VideoError("cannot remove " + file.string() + ": " + error.message());
}

}  // namespace

SegmentedVideoWriter::SegmentedVideoWriter(std::filesystem::path path, std::filesystem::path work_dir,
                                           const VideoSettings& settings, int frames_per_segment, int frames_pushed)
    : path_(std::move(path)),
      work_dir_(std::move(work_dir)),
      stem_(path_.stem().string()),
      settings_(settings),
      frames_per_segment_(frames_per_segment) {
  if (frames_per_segment < 1 || frames_pushed < 0) throw VideoError("segments of at least one frame, pushed >= 0");
  std::error_code error;
  std::filesystem::create_directories(work_dir_, error);
  if (error) throw VideoError("cannot create " + work_dir_.string() + ": " + error.message());
  remove_files_after(frames_pushed);
  const int open = frames_pushed / frames_per_segment_;
  for (int segment = 0; segment < open; ++segment)
    if (!std::filesystem::is_regular_file(segment_path(segment)))
      throw VideoError("cannot go on with " + path_.string() + ": its segment " + segment_path(segment).string() +
                       " is missing");
  for (int frame = open * frames_per_segment_; frame < frames_pushed; ++frame)
    if (!std::filesystem::is_regular_file(frame_path(frame)))
      throw VideoError("cannot go on with " + path_.string() + ": its frame " + frame_path(frame).string() +
                       " is missing");
  // the open segment again, from its kept frames: the same input gives the same segment
  frames_ = first_kept_frame_ = open * frames_per_segment_;
  while (frames_ < frames_pushed) {
    if (!segment_) open_segment();
    segment_->push(read_png(frame_path(frames_).string()));
    ++frames_;
  }
}

SegmentedVideoWriter::~SegmentedVideoWriter() = default;

std::filesystem::path SegmentedVideoWriter::segment_path(int segment) const {
  char name[32];
  std::snprintf(name, sizeof name, "-%04d.mp4", segment);
  return work_dir_ / (stem_ + name);
}

std::filesystem::path SegmentedVideoWriter::frame_path(int frame) const {
  char name[32];
  std::snprintf(name, sizeof name, "-%06d.png", frame);
  return work_dir_ / (stem_ + name);
}

// removes this video's files but the segments before the open one (that of frame
// frames_pushed) and the frames of the open segment before frames_pushed: a later segment
// or frame was written after the checkpoint, and a temp file by a writer killed mid-write
void SegmentedVideoWriter::remove_files_after(int frames_pushed) {
  const long long open = frames_pushed / frames_per_segment_;
  std::vector<std::filesystem::path> doomed;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(work_dir_)) {
    const std::string name = entry.path().filename().string();
    if (!is_this_videos(name, stem_)) continue;
    std::string extension;
    const long long n = numbered_file(name, stem_, extension);
    const bool kept_segment = extension == ".mp4" && n >= 0 && n < open;
    const bool kept_frame = extension == ".png" && n >= open * frames_per_segment_ && n < frames_pushed;
    if (!kept_segment && !kept_frame) doomed.push_back(entry.path());
  }
  for (const std::filesystem::path& file : doomed) remove_file(file);
}

void SegmentedVideoWriter::open_segment() {
  segment_ = std::make_unique<VideoWriter>(segment_path(frames_ / frames_per_segment_).string(), settings_);
}

// the segment's file complete (moved into place by VideoWriter::finish); its frames stay
// until a checkpoint comes after it
void SegmentedVideoWriter::close_segment() {
  segment_->finish();
  segment_.reset();
}

void SegmentedVideoWriter::checkpoint() {
  const int open_start = frames_ - frames_ % frames_per_segment_;
  for (; first_kept_frame_ < open_start; ++first_kept_frame_) {
    std::error_code error;  // a segment's last frame was never kept
    std::filesystem::remove(frame_path(first_kept_frame_), error);
    if (error) throw VideoError("cannot remove " + frame_path(first_kept_frame_).string() + ": " + error.message());
  }
}

void SegmentedVideoWriter::push(const Image& frame) {
  if (finished_) throw VideoError("video " + path_.string() + " is already finished");
  if (!segment_) open_segment();
  const bool closes_segment = (frames_ + 1) % frames_per_segment_ == 0;
  // the last frame of a segment is in the segment's file as soon as this returns
  try {
    if (!closes_segment) write_png(frame, frame_path(frames_).string(), PngCompression::fast);
  } catch (const ImageWriteError& e) {
    throw VideoError(e.what());
  }
  segment_->push(frame);
  ++frames_;
  if (closes_segment) close_segment();
}

void SegmentedVideoWriter::finish() {
  if (finished_) return;
  finished_ = true;
  if (segment_) close_segment();
  const int segments = (frames_ + frames_per_segment_ - 1) / frames_per_segment_;
  std::vector<std::filesystem::path> parts;
  for (int segment = 0; segment < segments; ++segment) parts.push_back(segment_path(segment));
  if (!parts.empty()) join_videos(parts, path_);
  remove_files_after(0);
  std::error_code error;
  if (std::filesystem::is_empty(work_dir_, error)) std::filesystem::remove(work_dir_, error);
}

}  // namespace render
