#include "app/run_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "render/force_axis.h"
#include "render/montage.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "scene/config_range.h"
#include "scene/output_folder.h"

namespace app {

namespace {

using scene::Range;

template <class E>
E choice(const scene::Config& cfg, const char* key, E fallback, const std::vector<std::pair<std::string, E>>& names,
         const char* description) {
  std::vector<std::string> words;
  std::string fallback_word;
  for (const auto& [w, e] : names) {
    words.push_back(w);
    if (e == fallback) fallback_word = w;
  }
  const std::string got = cfg.get_choice(key, fallback_word, words, description);
  for (const auto& [w, e] : names)
    if (w == got) return e;
  return fallback;
}

std::optional<std::array<double, 2>> optional_range(const scene::Config& cfg, const char* key, const char* unit,
                                                    const char* description) {
  const std::vector<double> v = cfg.get<std::vector<double>>(key, {}, {}, unit, description);
  if (v.empty()) return std::nullopt;
  if (v.size() != 2 || !(v[0] < v[1])) cfg.fail(key, "expected [low, high] with low < high");
  return std::array<double, 2>{v[0], v[1]};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

render::RenderSettings default_run_view() {
  render::RenderSettings v;
  v.plot = render::PlotPlacement::bottom;
  v.section_y_m = 0.0;
  return v;
}

RenderOutputSettings read_render_output_settings(const scene::Config& cfg) {
  const RenderOutputSettings d;
  RenderOutputSettings s;
  s.enabled = cfg.get<bool>("enabled", d.enabled, {}, {}, "render anything at all while the run simulates");
  render::RenderSettings& v = s.view;
  const render::RenderSettings& dv = d.view;
  v.width_px = cfg.get<int>("width_px", dv.width_px, Range::closed(16, 7680), "px", "image and video width (video: rounded down to even)");
  v.height_px = cfg.get<int>("height_px", dv.height_px, Range::closed(16, 4320), "px", "image and video height (video: rounded down to even)");
  v.camera = choice(cfg, "camera", dv.camera,
                    {{"side", render::CameraPreset::side},
                     {"three_quarter", render::CameraPreset::three_quarter},
                     {"follow_tool", render::CameraPreset::follow_tool},
                     {"dig_window", render::CameraPreset::window},
                     {"free", render::CameraPreset::free}},
                    "side: along y, orthographic, the whole bin; three_quarter; follow_tool: side view around the "
                    "bucket; dig_window: side view of the pile and the bucket's path, fixed (Figure 10; the pile "
                    "stage: as side); free: render.free_camera");
  const scene::Config cam = cfg.section("free_camera");
  v.free_camera.eye_m = cam.get<dem::Vec3>("eye_m", dv.free_camera.eye_m, {}, "m", "camera position (camera: free)");
  v.free_camera.target_m = cam.get<dem::Vec3>("target_m", dv.free_camera.target_m, {}, "m", "point looked at");
  v.free_camera.up = cam.get<dem::Vec3>("up", dv.free_camera.up, {}, {}, "up direction on the image");
  v.free_camera.vertical_fov_deg = cam.get<double>("vertical_fov_deg", dv.free_camera.vertical_fov_deg,
                                                   Range{0.0, 170.0, false, false}, "deg", "perspective field of view");
  v.free_camera.orthographic = cam.get<bool>("orthographic", dv.free_camera.orthographic, {}, {}, "parallel projection");
  v.free_camera.ortho_height_m = cam.get<double>("ortho_height_m", dv.free_camera.ortho_height_m, Range::positive(),
                                                 "m", "visible height when orthographic");
  if ((v.free_camera.eye_m - v.free_camera.target_m).norm() < 1e-9) cam.fail("eye_m", "eye and target coincide");
  v.view_margin = cfg.get<double>("view_margin", dv.view_margin, Range::closed(0.0, 0.5), {},
                                  "presets: empty border around the scene, fraction of its size");
  v.colour_by = choice(cfg, "colour_by", dv.colour_by,
                       {{"shape", render::ColourBy::shape},
                        {"height", render::ColourBy::height},
                        {"speed", render::ColourBy::speed},
                        {"palette", render::ColourBy::palette}},
                       "particle colours: per prototype, by centroid height, by speed, or gravel tones");
  v.colour_range = optional_range(cfg, "colour_range", "m or m/s", "colour bar ends (height or speed); from the data if absent");
  v.plates = choice(cfg, "plates", dv.plates,
                    {{"transparent", render::PlateStyle::transparent},
                     {"outline", render::PlateStyle::outline},
                     {"hidden", render::PlateStyle::hidden}},
                    "bin plates: see-through with outlines, outlines only, or not drawn");
  const bool section = cfg.get<bool>("section", dv.section_y_m.has_value(), {}, {},
                                     "cutaway: draw only what lies at y >= section_y_m (the pile's and bucket's section)");
  const double section_y = cfg.get<double>("section_y_m", dv.section_y_m.value_or(0.0), {}, "m",
                                           "y of the cutaway plane (0: the bucket's centre line)");
  v.section_y_m = section ? std::optional<double>(section_y) : std::nullopt;
  v.msaa_samples = cfg.get<int>("msaa_samples", dv.msaa_samples, Range::closed(1, 8), {}, "antialiasing samples per pixel");
  v.shadows = cfg.get<bool>("shadows", dv.shadows, {}, {}, "directional light's shadow map");
  v.shadow_map_px = cfg.get<int>("shadow_map_px", dv.shadow_map_px, Range::closed(256, 8192), "px", "shadow map size");
  v.plot = choice(cfg, "plot", dv.plot,
                  {{"bottom", render::PlotPlacement::bottom},
                   {"right", render::PlotPlacement::right},
                   {"none", render::PlotPlacement::none}},
                  "live force plot under or beside the picture (dig only)");
  v.plot_fraction = cfg.get<double>("plot_fraction", dv.plot_fraction, Range::closed(0.1, 0.6), {},
                                    "share of the image height (bottom) or width (right) given to the plot");
  v.time_stamp = cfg.get<bool>("time_stamp", dv.time_stamp, {}, {}, "\"T = 8.8 s\" (time since first contact)");
  v.scale_bar = cfg.get<bool>("scale_bar", dv.scale_bar, {}, {},
                             "scale bar of 1, 2 or 5 x 10^k m (at most 15 % of the view's width), labelled in m; "
                             "orthographic views only");
  v.legend = cfg.get<bool>("legend", dv.legend, {}, {}, "legend of shapes or colour bar");
  if (const auto font = cfg.get_file("font", "TrueType font of all text (default: DejaVu Sans)")) v.font_path = font->string();
  v.backend = choice(cfg, "gl_backend", dv.backend,
                     {{"auto", render::GlBackend::automatic}, {"osmesa", render::GlBackend::osmesa}, {"egl", render::GlBackend::egl}},
                     "OpenGL backend (auto: $BUCKETDEM_GL, else OSMesa, else EGL)");

  s.video_fps = cfg.get<int>("video_fps", d.video_fps, Range::closed(1, 240), "1/s",
                             "video frames per second of simulated time (played back at the same rate)");
  s.video_crf = cfg.get<int>("video_crf", d.video_crf, Range::closed(0, 51), {}, "x264 quality: lower is better and larger");
  s.dig_video = cfg.get<bool>("dig_video", d.dig_video, {}, {}, "write DIR/dig.mp4");
  s.pile_video = cfg.get<bool>("pile_video", d.pile_video, {}, {}, "write DIR/pile.mp4 (pile formation)");
  s.snapshot_times_s = cfg.get<std::vector<double>>("snapshot_times_s", d.snapshot_times_s, {}, "s",
                                                    "dig times since first contact of the PNG snapshots and the montage");
  for (std::size_t i = 1; i < s.snapshot_times_s.size(); ++i)
    if (!(s.snapshot_times_s[i - 1] < s.snapshot_times_s[i])) cfg.fail("snapshot_times_s", "times must increase");
  s.snapshot_plot = cfg.get<bool>("snapshot_plot", d.snapshot_plot, {}, {}, "snapshots with the force plot");
  s.montage_columns = cfg.get<int>("montage_columns", d.montage_columns, Range::closed(1, 12), {}, "panels per montage row");
  s.plot_force_range_N = optional_range(cfg, "plot_force_range_N", "N",
                                        "force axis of the plot at the start (grown by doubling when exceeded); "
                                        "absent: from the operator's force limit and a full bucket's weight");
  if (s.plot_force_range_N && !((*s.plot_force_range_N)[0] <= 0.0 && (*s.plot_force_range_N)[1] > 0.0))
    cfg.fail("plot_force_range_N", "expected [low, high] with low <= 0 < high");
  return s;
}

double expected_payload_weight_N(const dem::Model& model, int bucket_body) {
  if (bucket_body < 0 || std::size_t(bucket_body) >= model.bodies.size()) return 0.0;
  std::vector<dem::Vec3> points;
  for (const dem::KinematicPart& part : model.bodies[std::size_t(bucket_body)].parts)
    points.insert(points.end(), part.shape.vertices().begin(), part.shape.vertices().end());
  if (points.size() < 4) return 0.0;
  // a gravel pile's solid fraction is 0.55-0.62; the bucket is rarely fuller than level
  constexpr double kSolidFraction = 0.6;
  try {
    return dem::ConvexPolyhedron::hull(points).mass_properties().volume_m3 * kSolidFraction *
           model.particle_density_kg_m3 * model.gravity_m_s2.norm();
  } catch (const dem::GeometryError&) {
    return 0.0;  // a flat tool holds no payload
  }
}

std::array<double, 2> starting_plot_force_range_N(const RenderOutputSettings& settings, const dem::Model& model,
                                                  int bucket_body) {
  if (settings.plot_force_range_N) return *settings.plot_force_range_N;
  // the push ends at the force limit (overshooting it by a step's rise); 20 % headroom
  const double peak_N = std::max(settings.operator_force_limit_N, expected_payload_weight_N(model, bucket_body));
  return render::starting_force_range_N(1.2 * peak_N);
}

RunRenderer::RunRenderer(const RenderOutputSettings& settings, const std::filesystem::path& out_dir, std::string stage,
                         const std::filesystem::path& bucket_mesh, int bucket_body)
    : settings_(settings), out_dir_(out_dir), stage_(std::move(stage)) {
  if (stage_ != "pile" && stage_ != "dig") throw std::invalid_argument("RunRenderer: stage must be pile or dig, got " + stage_);
  if (!bucket_mesh.empty() && bucket_body >= 0) frame_options_ = {bucket_mesh, bucket_body};
  bucket_body_ = bucket_body;
  video_wanted_ = settings_.enabled && (stage_ == "dig" ? settings_.dig_video : settings_.pile_video);
  if (settings_.enabled && stage_ == "dig") {
    snapshot_times_s_ = settings_.snapshot_times_s;
    std::sort(snapshot_times_s_.begin(), snapshot_times_s_.end());
  }
}

// no finish(): a stage stopped short keeps its video's segments for a resume
RunRenderer::~RunRenderer() = default;

void RunRenderer::set_measured_forces(std::vector<render::ForceSample> measured) { measured_ = std::move(measured); }

int RunRenderer::video_frames() const { return video_ ? video_->frames_written() : 0; }

std::filesystem::path RunRenderer::snapshot_path(double plot_time_s) const {
  char name[64];
  std::snprintf(name, sizeof name, "%s-T%04.1fs.png", stage_.c_str(), plot_time_s);
  return out_dir_ / "images" / name;
}

render::Image RunRenderer::render_frame(const dem::Model& model, const dem::State& state, double plot_time_s,
                                        std::span<const render::ForceSample> forces, const render::RenderSettings& view) {
  render::FrameScene frame = frame_of_state(model, state, frame_options_);
  frame.time_s = plot_time_s;
  render::RenderSettings v = view;
  if (stage_ == "pile") v.plot = render::PlotPlacement::none;  // no bucket, no forces
  if (v.plot != render::PlotPlacement::none) {
    frame.simulated_forces.assign(forces.begin(), forces.end());
    frame.measured_forces = measured_;
    // the time axis fixed from the first sample to the last snapshot, so the video does not rescale
    double t0 = 0.0, t1 = snapshot_times_s_.empty() ? plot_time_s : snapshot_times_s_.back();
    for (const auto* series : {&frame.simulated_forces, &frame.measured_forces})
      if (!series->empty()) t0 = std::min(t0, series->front().time_s), t1 = std::max(t1, series->back().time_s);
    t1 = std::max(t1, plot_time_s);
    if (t1 > t0) frame.plot_time_range_s = std::array<double, 2>{t0, t1};
    // the force axis: fixed, grown by doubling only when a sample leaves it (the whole
    // measured record counts from the first frame: it is known from the start)
    if (!force_range_N_) force_range_N_ = starting_plot_force_range_N(settings_, model, bucket_body_);
    force_range_N_ = render::grow_force_range_N(*force_range_N_, frame.measured_forces);
    force_range_N_ = render::grow_force_range_N(*force_range_N_, frame.simulated_forces);
    frame.plot_force_range_N = force_range_N_;
  }
  return render::shared_renderer(v.backend).render(frame, v);
}

void RunRenderer::start(double stage_time_s, double plot_time_s) {
  started_ = true;
  const double fps = settings_.video_fps;
  // a resumed run starts mid-stage: its video goes on from the frames drawn before the
  // checkpoint, and snapshots already passed are not taken again (the first run's PNGs stay)
  if (resumed_after_s_) {
    // exactly what the uninterrupted run had drawn by the end of the checkpoint's step
    const auto [stage_s, plot_s] = *resumed_after_s_;
    while (stage_s + 1e-9 >= double(next_frame_) / fps) ++next_frame_;
    while (next_snapshot_ < snapshot_times_s_.size() && plot_s + 1e-9 >= snapshot_times_s_[next_snapshot_])
      ++next_snapshot_;
  } else {
    // (the first call of a fresh stage comes one step in: frame 0 is still its own)
    const double frames_in = stage_time_s * fps;
    first_frame_ = next_frame_ = frames_in < 1.0 ? 0 : (long long)std::ceil(frames_in - 1e-6);
    while (next_snapshot_ < snapshot_times_s_.size() && snapshot_times_s_[next_snapshot_] < plot_time_s - 1e-9)
      ++next_snapshot_;
  }
}

// the stage's video writer: new, or going on after the frames drawn before a resume
void RunRenderer::open_video() {
  video_path_ = out_dir_ / (stage_ + ".mp4");
  scene::create_output_folder(out_dir_);
  const render::VideoSettings video{settings_.view.width_px, settings_.view.height_px, settings_.video_fps,
                                    settings_.video_crf};
  const int frames_per_segment = settings_.video_fps;  // one second of video
  const int frames_drawn = static_cast<int>(next_frame_ - first_frame_);
  if (frames_drawn > 0) {
    try {
      video_ = std::make_unique<render::SegmentedVideoWriter>(video_path_, video_work_dir(), video,
                                                              frames_per_segment, frames_drawn);
      return;
    } catch (const render::VideoError& e) {
      std::fprintf(stderr, "bucketdem: warning: %s; %s starts at the resume\n", e.what(), video_path_.string().c_str());
      first_frame_ = next_frame_;
    }
  }
  video_ = std::make_unique<render::SegmentedVideoWriter>(video_path_, video_work_dir(), video, frames_per_segment);
}

void RunRenderer::after_step(const dem::Model& model, const dem::State& state, double stage_time_s, double plot_time_s,
                             std::span<const render::ForceSample> forces) {
  if (!settings_.enabled || finished_) return;
  const double fps = settings_.video_fps;
  if (!started_) start(stage_time_s, plot_time_s);
  const bool frame_due = video_wanted_ && stage_time_s + 1e-9 >= double(next_frame_) / fps;
  const bool snapshot_due =
      next_snapshot_ < snapshot_times_s_.size() && plot_time_s + 1e-9 >= snapshot_times_s_[next_snapshot_];
  if (!frame_due && !snapshot_due) return;  // the common case: no GL work at all

  const auto clock = std::chrono::steady_clock::now();
  if (frame_due) {
    if (!video_) open_video();
    const render::Image image = render_frame(model, state, plot_time_s, forces, settings_.view);
    // a step longer than 1/fps: the frame repeats, so that video time stays simulated time
    while (stage_time_s + 1e-9 >= double(next_frame_) / fps) {
      video_->push(image);
      ++next_frame_;
    }
  }
  if (snapshot_due) {
    render::RenderSettings view = settings_.view;
    if (!settings_.snapshot_plot) view.plot = render::PlotPlacement::none;
    const render::Image image = render_frame(model, state, plot_time_s, forces, view);
    scene::create_output_folder(out_dir_ / "images");
    while (next_snapshot_ < snapshot_times_s_.size() && plot_time_s + 1e-9 >= snapshot_times_s_[next_snapshot_])
      render::write_png(image, snapshot_path(snapshot_times_s_[next_snapshot_++]).string());
  }
  wall_s_ += seconds_since(clock);
}

void RunRenderer::resume_after(double stage_time_s, double plot_time_s) {
  resumed_after_s_ = std::array<double, 2>{stage_time_s, plot_time_s};
}

void RunRenderer::checkpoint_taken() {
  if (video_) video_->checkpoint();
}

void RunRenderer::finish() {
  if (finished_) return;
  finished_ = true;
  const auto clock = std::chrono::steady_clock::now();
  // a run resumed at its end draws no frame more: its video is still joined
  if (!started_ && resumed_after_s_) start(0.0, 0.0);
  if (!video_ && video_wanted_ && next_frame_ > first_frame_) open_video();
  if (video_) video_->finish();
  std::vector<render::Image> panels;
  for (double t : snapshot_times_s_)
    if (std::filesystem::exists(snapshot_path(t))) panels.push_back(render::read_png(snapshot_path(t).string()));
  if (!panels.empty())
    render::write_png(render::montage(panels, {.columns = settings_.montage_columns}),
                      (out_dir_ / "images" / "montage.png").string());
  wall_s_ += seconds_since(clock);
}

}  // namespace app
