// What `bucketdem run` renders while it simulates (the scene's `render:` section):
// a video of a stage (one frame each time simulated time passes 1/fps), PNG snapshots at
// given dig times and their montage (the paper's Figure 10). Nothing is drawn, and no GL
// context is created, until a frame or snapshot is due: between those after_step costs
// two comparisons. The video is written in one-second segments under DIR/.video
// (segmented_video_writer.h) and joined into DIR/STAGE.mp4 by finish(), so that a run
// resumed from a checkpoint ends with the uninterrupted run's video.
//
//   app::RunRenderer renderer(settings, out_dir, "dig", bucket_mesh, bucket_body);
//   for (each step) renderer.after_step(model, state, stage_time_s, time_since_contact_s, forces);
//   renderer.finish();  // joins dig.mp4, writes images/montage.png
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/frame_of_state.h"
#include "dem/model.h"
#include "dem/state.h"
#include "render/frame.h"
#include "render/image.h"
#include "render/render_settings.h"
#include "render/segmented_video_writer.h"
#include "scene/config.h"

namespace app {

// runs: side view cut at the bucket's centre line (section_y_m = 0), force plot under the picture
render::RenderSettings default_run_view();

struct RenderOutputSettings {
  bool enabled = true;
  render::RenderSettings view = default_run_view();  // video frames: size, camera, colouring, plot, ...
  int video_fps = 25;    // frames per simulated second; whole, since H.264 time bases are 1/fps
  int video_crf = 20;    // x264 quality (lower: better, larger)
  bool dig_video = true;     // DIR/dig.mp4
  bool pile_video = false;   // DIR/pile.mp4 (pile formation; long)
  // dig times (s since the bucket's first contact) of the PNG snapshots and the montage (Figure 10)
  std::vector<double> snapshot_times_s = {0, 4.4, 8.8, 13.2, 17.6, 22.0};
  bool snapshot_plot = false;  // snapshots without the force plot, as in the paper's figure
  int montage_columns = 2;
  // the plot's force axis (docs/rendering.md, "Force axis"): starts at plot_force_range_N
  // if given, else from the larger of the operator's force limit and a full bucket's
  // weight; grows only by doubling a side the data leave, so a video does not rescale
  std::optional<std::array<double, 2>> plot_force_range_N;
  // trajectory.operator.force_limit_N (not in the render section: the caller copies it in)
  double operator_force_limit_N = 200.0;
};

// Reads the scene's `render:` section (keys in docs/rendering.md); throws scene::InputError.
// Unknown keys are left to the caller's reject_unused().
RenderOutputSettings read_render_output_settings(const scene::Config& render_section);

// the weight of a full bucket (N): its hull's volume of grains at a solid fraction of 0.6,
// the particles' density, |g|; 0 without a bucket body (bucket_body < 0)
double expected_payload_weight_N(const dem::Model& model, int bucket_body);

// where the force axis starts: settings.plot_force_range_N, else
// render::starting_force_range_N(1.2 x max(force limit, expected payload weight))
std::array<double, 2> starting_plot_force_range_N(const RenderOutputSettings& settings, const dem::Model& model,
                                                  int bucket_body);

class RunRenderer {
 public:
  // stage: "pile" or "dig" (file names, which video flag applies; snapshots only in "dig").
  // bucket_mesh empty or bucket_body -1: the bucket, if any, is drawn as boxes.
  RunRenderer(const RenderOutputSettings& settings, const std::filesystem::path& out_dir, std::string stage,
              const std::filesystem::path& bucket_mesh, int bucket_body);
  ~RunRenderer();
  RunRenderer(const RunRenderer&) = delete;
  RunRenderer& operator=(const RunRenderer&) = delete;

  // measured load cells (time since first contact), drawn dashed in the live plot
  void set_measured_forces(std::vector<render::ForceSample> measured);

  // after every step. stage_time_s: time since the stage began (video clock); plot_time_s:
  // time since first contact (time stamp, plot, snapshot times; in "pile" the stage time);
  // forces: the samples recorded so far, for the live plot
  void after_step(const dem::Model& model, const dem::State& state, double stage_time_s, double plot_time_s,
                  std::span<const render::ForceSample> forces);

  // a stage resumed from a checkpoint taken at these times (after that step's after_step):
  // the frames and snapshots due by then were drawn before the resume. The video goes on
  // from the frames and segments in DIR/.video (those drawn after the checkpoint dropped);
  // where they are missing it starts again at the resume, with a warning. Call before the
  // first after_step; without it a late first call skips what lies before its own times.
  void resume_after(double stage_time_s, double plot_time_s);

  // the run has just written a checkpoint (after this step's after_step): the video's kept
  // frames that no resume from it needs are removed. Without it they stay until finish().
  void checkpoint_taken();

  // joins the video into DIR/STAGE.mp4, writes images/montage.png from every snapshot PNG
  // present (those of an interrupted run before a resume included); idempotent. Without
  // it (a run stopped by an error) the video's segments stay for a resume to go on from.
  void finish();

  double wall_seconds() const { return wall_s_; }              // time spent rendering and encoding
  int video_frames() const;                                     // frames written so far
  std::filesystem::path video_path() const { return video_path_; }  // empty until the first frame
  // where the video's segments and the open segment's frames are kept until finish()
  std::filesystem::path video_work_dir() const { return out_dir_ / ".video"; }
  std::filesystem::path snapshot_path(double plot_time_s) const;    // DIR/images/dig-T08.8s.png
  // the plot's force axis as last drawn (empty before the first frame with a plot)
  std::optional<std::array<double, 2>> plot_force_range_N() const { return force_range_N_; }

 private:
  void start(double stage_time_s, double plot_time_s);
  void open_video();
  render::Image render_frame(const dem::Model& model, const dem::State& state, double plot_time_s,
                             std::span<const render::ForceSample> forces, const render::RenderSettings& view);

  RenderOutputSettings settings_;
  std::filesystem::path out_dir_;
  std::string stage_;
  FrameOptions frame_options_;
  bool video_wanted_ = false;
  std::vector<render::ForceSample> measured_;
  int bucket_body_ = -1;
  std::optional<std::array<double, 2>> force_range_N_;  // only grows (doubling), see the settings

  bool started_ = false;             // first after_step seen
  std::optional<std::array<double, 2>> resumed_after_s_;  // resume_after's stage and plot times
  long long first_frame_ = 0;        // video frame k shows stage time k / fps
  long long next_frame_ = 0;
  std::size_t next_snapshot_ = 0;   // index into the sorted snapshot times
  std::vector<double> snapshot_times_s_;
  std::unique_ptr<render::SegmentedVideoWriter> video_;
  std::filesystem::path video_path_;
  bool finished_ = false;
  double wall_s_ = 0.0;
};

}  // namespace app
