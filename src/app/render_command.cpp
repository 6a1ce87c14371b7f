// bucketdem render RUN_DIR: draws a finished (or partial) run again from its files,
// without simulating: the particles from snapshots/dig-NNNN.vtp, the bucket's pose at
// each snapshot's time from forces.csv, the bin and the render settings from the scene
// named in run-request.txt (with the run's --set overrides, then the user's render.*
// ones), the forces for the plot from forces.csv, a measurement dashed beside them.
// So a different camera, colouring or size costs minutes of rendering, not a new run.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/measured_data.h"
#include "analysis/preprocessing.h"
#include "app/cli.h"
#include "app/commands.h"
#include "app/dig_window.h"
#include "app/exit_codes.h"
#include "app/measured_plot_samples.h"
#include "app/run_settings.h"
#include "app/frame_of_state.h"
#include "app/output_claim.h"
#include "app/run_renderer.h"
#include "app/test_bed.h"
#include "dem/particles.h"
#include "render/force_axis.h"
#include "render/montage.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "render/video_writer.h"
#include "scene/bucket_settings.h"
#include "scene/config.h"
#include "scene/dig_settings.h"
#include "scene/csv_reader.h"
#include "scene/input_error.h"
#include "scene/pile_scene.h"
#include "scene/planar_pose.h"
#include "scene/trajectory_settings.h"
#include "scene/vtk_particles.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Draws a run again from the files it wrote (docs/run-output.md), without simulating:
the particles of every RUN_DIR/snapshots/dig-NNNN.vtp, the bucket at the pose
forces.csv records for that time, the bin and the view from the run's scene (the file
and overrides in run-request.txt) and its render: section (docs/rendering.md). Works
on a partial run: snapshots later than forces.csv's last row are skipped (no pose).
Neither --snapshots nor --video: --snapshots.
)";

constexpr const char* kFooter = R"(Exit codes: 0 done, 1 rendering failed, 2 bad command line, 3 bad input file (the
message names it), 5 DIR cannot be written or holds other output.
)";

// --- the run's files ---------------------------------------------------------------------

// the columns of forces.csv that re-rendering needs (docs/run-output.md)
struct ForcesTable {
  std::vector<double> time_s, absolute_time_s, fx_N, fz_N, x_m, z_m, pitch_deg;
  // time since first contact = absolute time - contact_s (0 if the bucket never touched)
  double contact_s = 0.0;
};

ForcesTable read_forces_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw scene::InputError(file.string() + ": cannot open it (every run writes forces.csv)");
  ForcesTable t;
  std::vector<double>* const targets[] = {&t.time_s, &t.absolute_time_s, &t.fx_N, &t.fz_N,
                                          &t.x_m,    &t.z_m,             &t.pitch_deg};
  const char* const names[] = {"time_s", "absolute_time_s", "fx_N", "fz_N", "x_m", "z_m", "pitch_deg"};
  std::vector<std::vector<double>*> column_target;  // per file column: where it goes (or null)
  scene::CsvReader reader(in, {.comment_lines = true});
  bool header = false;
  for (scene::CsvRow row; reader.next(row);) {
    if (row.blank) continue;
    const std::size_t line_no = row.line;
    if (!row.error.empty())
      throw scene::InputError(file.string() + ":" + std::to_string(line_no) + ": column " +
                              std::to_string(row.error_cell) + ": " + row.error);
    const std::vector<std::string>& cells = row.cells;
    if (!header) {
      header = true;
      column_target.assign(cells.size(), nullptr);
      for (std::size_t k = 0; k < std::size(names); ++k) {
        const auto at = std::find(cells.begin(), cells.end(), names[k]);
        if (at == cells.end())
          throw scene::InputError(file.string() + ":" + std::to_string(line_no) + ": no column " + names[k]);
        column_target[std::size_t(at - cells.begin())] = targets[k];
      }
      continue;
    }
    if (cells.size() != column_target.size())
      throw scene::InputError(file.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                              " cells, the header has " + std::to_string(column_target.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (!column_target[c]) continue;
      double v = 0;
      const char* end = cells[c].data() + cells[c].size();
      const auto [ptr, ec] = std::from_chars(cells[c].data(), end, v);
      if (cells[c].empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
        throw scene::InputError(file.string() + ":" + std::to_string(line_no) + ": column " + std::to_string(c + 1) +
                                ": not a number: '" + scene::csv_cell_shown(cells[c]) + "'");
      column_target[c]->push_back(v);
    }
    if (t.absolute_time_s.size() >= 2 && !(t.absolute_time_s.back() > t.absolute_time_s[t.absolute_time_s.size() - 2]))
      throw scene::InputError(file.string() + ":" + std::to_string(line_no) + ": absolute_time_s does not increase");
  }
  if (!header) throw scene::InputError(file.string() + ": empty (no header)");
  if (t.time_s.size() < 2)
    throw scene::InputError(file.string() + ": " + std::to_string(t.time_s.size()) +
                            " rows; at least two are needed for the bucket's pose");
  t.contact_s = t.absolute_time_s.front() - t.time_s.front();
  return t;
}

// The bucket's pose at a dig time, linear between rows. Rows are 1/100 s apart, so a
// snapshot lies between two of them, except the first (the dig's t = 0, one interval
// before the first row) and, in a partial run, those after the last saved row: up to one
// interval beyond either end the line through the two end rows continues; further out
// the pose is unknown (empty).
std::optional<scene::PlanarPose> bucket_pose_at(const ForcesTable& t, double absolute_time_s) {
  const std::vector<double>& times = t.absolute_time_s;
  const std::size_t n = times.size();
  const double first_step = times[1] - times[0], last_step = times[n - 1] - times[n - 2];
  if (absolute_time_s < times[0] - first_step * (1 + 1e-6) || absolute_time_s > times[n - 1] + last_step * (1 + 1e-6))
    return std::nullopt;
  std::size_t hi = std::size_t(std::upper_bound(times.begin(), times.end(), absolute_time_s) - times.begin());
  hi = std::clamp<std::size_t>(hi, 1, n - 1);
  const std::size_t lo = hi - 1;
  const double f = (absolute_time_s - times[lo]) / (times[hi] - times[lo]);
  const auto at = [&](const std::vector<double>& v) { return v[lo] + f * (v[hi] - v[lo]); };
  return scene::PlanarPose{at(t.x_m), at(t.z_m), at(t.pitch_deg) * 3.141592653589793 / 180.0};
}

struct SnapshotFile {
  int index = 0;
  std::filesystem::path path;
};

std::vector<SnapshotFile> list_snapshots(const std::filesystem::path& run_dir) {
  const std::filesystem::path dir = run_dir / "snapshots";
  std::vector<SnapshotFile> files;
  std::error_code ec;
  const std::regex name(R"(dig-(\d{4,})\.vtp)");
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string leaf = entry.path().filename().string();
    if (std::regex_match(leaf, m, name)) files.push_back({std::stoi(m[1]), entry.path()});
  }
  if (files.empty())
    throw scene::InputError(dir.string() + ": no dig-NNNN.vtp snapshots (the scene's output.snapshot_interval_s "
                                           "was 0, or the dig had not begun)");
  std::sort(files.begin(), files.end(), [](const SnapshotFile& a, const SnapshotFile& b) { return a.index < b.index; });
  return files;
}

// --- the command -------------------------------------------------------------------------

struct Request {
  std::filesystem::path run_dir, out_dir, measured;
  std::vector<std::string> render_overrides;
  bool snapshots = false, video = false, force = false, verbose = false;
};

// a snapshot's image written, with its time on the plot's axis (for the montage)
struct Written {
  double plot_time_s;
  std::filesystem::path png;
};

// The run's scene and records, read before any drawing, and the frames' fixed parts: the dig's
// model (the bin with its gate removed and the bucket, as run_scene builds it), the plot's axes
// and the video's rate
class RunRedraw {
 public:
  explicit RunRedraw(const Request& request);
  int run();

 private:
  bool draw(const SnapshotFile& file);
  void write_montage() const;

  const Request& request_;
  const std::chrono::steady_clock::time_point clock_start_ = std::chrono::steady_clock::now();
  RunSettings run_;
  dem::Model model_;
  int bucket_body_ = 0;
  dem::State bodies_only_;
  std::vector<dem::ConvexPolyhedron> prototypes_;
  ForcesTable forces_;
  std::vector<render::ForceSample> simulated_, measured_;
  std::vector<SnapshotFile> snapshots_;
  double interval_s_ = 1.0;
  int fps_ = 1, repeats_ = 1;
  double t0_ = 0.0, t1_ = 0.0;
  std::array<double, 2> force_range_{};
  render::Renderer* renderer_ = nullptr;
  std::optional<render::VideoWriter> video_;
  std::vector<Written> pngs_;
};

// the scene as the run read it (every section, so that a misspelt render key is caught), with
// the render overrides asked for
RunSettings redraw_settings(const Request& request) {
  std::filesystem::path scene_file;
  std::vector<std::string> overrides = read_run_request(request.run_dir, scene_file);
  overrides.insert(overrides.end(), request.render_overrides.begin(), request.render_overrides.end());
  return read_run_settings(scene::Config::load(scene_file, overrides));
}

RunRedraw::RunRedraw(const Request& request) : request_(request), run_(redraw_settings(request)) {
  const scene::PileScene& ps = run_.pile;
  model_ = ps.engine.model;
  bucket_body_ = int(model_.bodies.size());
  model_.bodies.push_back(run_.bucket.body);
  dem::init_bodies(model_, bodies_only_);
  bodies_only_.bodies[std::size_t(ps.bin.gate_body)].active = false;
  for (const dem::ParticleShape& s : model_.shapes) prototypes_.push_back(s.shape);

  forces_ = read_forces_csv(request.run_dir / "forces.csv");
  for (std::size_t i = 0; i < forces_.time_s.size(); ++i)
    simulated_.push_back({forces_.time_s[i], forces_.fx_N[i], forces_.fz_N[i]});
  if (!request.measured.empty()) measured_ = measured_plot_samples(request.measured);
  snapshots_ = list_snapshots(request.run_dir);

  // one frame per snapshot; snapshot intervals over 1 s repeat it to keep real time
  const scene::DigSettings& dig = run_.dig;
  interval_s_ = dig.snapshot_interval_s > 0 ? dig.snapshot_interval_s : 1.0;
  fps_ = std::max(1, int(std::lround(1.0 / interval_s_)));
  repeats_ = std::max(1, int(std::lround(interval_s_ * fps_)));

  // plot axes fixed for every frame: the whole record is known before the first one
  // (snapshot k was taken at dig time k x interval, within a step)
  t0_ = std::min({0.0, simulated_.front().time_s, snapshots_.front().index * interval_s_ - forces_.contact_s});
  t1_ = simulated_.back().time_s;
  if (!measured_.empty()) t0_ = std::min(t0_, measured_.front().time_s), t1_ = std::max(t1_, measured_.back().time_s);
  force_range_ = starting_plot_force_range_N(run_.render, model_, bucket_body_);
  // the dig's start: the line through forces.csv's first rows at dig time 0, where the run began
  if (const std::optional<scene::PlanarPose> start = bucket_pose_at(forces_, 0.0))
    run_.render = with_dig_window(run_.render, run_, *start);
  force_range_ = render::grow_force_range_N(render::grow_force_range_N(force_range_, simulated_), measured_);
}

// One snapshot drawn into the video and (with --snapshots) its image; false when forces.csv
// holds no pose for its time
bool RunRedraw::draw(const SnapshotFile& file) {
  const RenderOutputSettings& settings = run_.render;
  const scene::ParticleSnapshotData particles = scene::read_particles_vtp(file.path, prototypes_);
  const std::optional<scene::PlanarPose> pose = bucket_pose_at(forces_, particles.time_s);
  if (!pose) {
    std::fprintf(stderr, "bucketdem render: %s: dig time %.3f s is beyond forces.csv (%.3f s): skipped\n",
                 file.path.string().c_str(), particles.time_s, forces_.absolute_time_s.back());
    return false;
  }
  dem::State state = bodies_only_;
  state.bodies[std::size_t(bucket_body_)].pose = pose->to_pose();
  render::FrameScene frame = frame_of_state(model_, state, FrameOptions{run_.bucket.mesh_file, bucket_body_});
  for (std::size_t i = 0; i < particles.positions_m.size(); ++i)
    frame.particles.push_back({particles.shape_ids[i], particles.positions_m[i], particles.orientations[i],
                               particles.sizes_m[i], particles.speeds_m_s[i]});
  frame.time_s = particles.time_s - forces_.contact_s;
  frame.simulated_forces = simulated_;
  frame.measured_forces = measured_;
  if (t1_ > t0_) frame.plot_time_range_s = std::array<double, 2>{t0_, t1_};
  frame.plot_force_range_N = force_range_;

  render::RenderSettings with_plot = settings.view;
  render::RenderSettings snapshot_view = settings.view;
  if (!settings.snapshot_plot) snapshot_view.plot = render::PlotPlacement::none;
  std::optional<render::Image> plotted;
  if (video_) {
    plotted = renderer_->render(frame, with_plot);
    for (int k = 0; k < repeats_; ++k) video_->push(*plotted);
  }
  if (request_.snapshots) {
    char name[32];
    std::snprintf(name, sizeof name, "dig-%04d.png", file.index);
    const std::filesystem::path png = request_.out_dir / name;
    const bool same_view = settings.snapshot_plot || with_plot.plot == render::PlotPlacement::none;
    render::write_png(plotted && same_view ? *plotted : renderer_->render(frame, snapshot_view), png.string());
    pngs_.push_back({frame.time_s, png});
  }
  return true;
}

// the panels nearest to the scene's snapshot times (the paper's T = 0, 4.4, ... 22 s), within
// half the snapshots' spacing; none near: every snapshot
void RunRedraw::write_montage() const {
  const RenderOutputSettings& settings = run_.render;
  std::vector<std::size_t> chosen;
  for (double t : settings.snapshot_times_s) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < pngs_.size(); ++i)
      if (std::abs(pngs_[i].plot_time_s - t) < std::abs(pngs_[best].plot_time_s - t)) best = i;
    if (std::abs(pngs_[best].plot_time_s - t) <= 0.5 * interval_s_ + 1e-9 &&
        std::find(chosen.begin(), chosen.end(), best) == chosen.end())
      chosen.push_back(best);
  }
  if (chosen.empty())
    for (std::size_t i = 0; i < pngs_.size(); ++i) chosen.push_back(i);
  std::vector<render::Image> panels;
  for (std::size_t i : chosen) panels.push_back(render::read_png(pngs_[i].png.string()));
  render::write_png(render::montage(panels, {.columns = settings.montage_columns}),
                    (request_.out_dir / "montage.png").string());
}

int RunRedraw::run() {
  const RenderOutputSettings& settings = run_.render;
  claim_render_folder("--out", request_.out_dir, request_.force);
  scene::create_output_folder(request_.out_dir);
  renderer_ = &render::shared_renderer(settings.view.backend);
  if (request_.verbose) std::printf("%s\n", render::describe_gl(*renderer_).c_str());
  if (request_.video)
    video_.emplace((request_.out_dir / "dig.mp4").string(),
                   render::VideoSettings{settings.view.width_px, settings.view.height_px, fps_, settings.video_crf});
  int drawn = 0;
  for (const SnapshotFile& file : snapshots_) drawn += draw(file) ? 1 : 0;
  if (drawn == 0) {
    video_.reset();  // a video of no frames is no output
    std::filesystem::remove(request_.out_dir / "dig.mp4");
    throw scene::InputError((request_.run_dir / "forces.csv").string() +
                            ": no snapshot lies within its times, nothing drawn");
  }
  if (video_) video_->finish();
  if (request_.snapshots && !pngs_.empty()) write_montage();
  std::printf("render: %d snapshot(s) of %s drawn in %.1f s", drawn, request_.run_dir.string().c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start_).count());
  if (request_.snapshots) std::printf(", %s/dig-NNNN.png and montage.png", request_.out_dir.string().c_str());
  if (video_)
    std::printf(", %s/dig.mp4 (%d frames at %d fps)", request_.out_dir.string().c_str(), video_->frames_written(), fps_);
  std::printf("\n");
  return kExitOk;
}

// the command line into a Request
struct RenderCommandLine {
  std::string run_dir, out, measured;
  Request request;
};

void add_options(CLI::App& app, RenderCommandLine& c) {
  Request& r = c.request;
  app.add_option("RUN_DIR", c.run_dir, "a `bucketdem run` output directory")->required()->type_name("");
  add_text(app, "--out", c.out, "DIR",
           "where the images go (default RUN_DIR/render); a folder that holds an earlier render's images is "
           "refused (exit 5) unless --force, one that holds other files always");
  add_repeatable(app, "--set", r.render_overrides, "render.KEY=VALUE",
                 "change a render key, e.g. --set render.camera=three_quarter --set render.colour_by=speed --set "
                 "render.width_px=640 (only render.* keys: the physics is the run's)");
  add_text(app, "--measured", c.measured, "M.csv",
           "a measured record (its metadata M.meta.yaml beside it), drawn dashed in the force plot, time 0 at its "
           "first contact");
  add_flag(app, "--snapshots", r.snapshots,
           "DIR/dig-NNNN.png for every snapshot (render.snapshot_plot: with the force plot) and DIR/montage.png of "
           "those nearest to render.snapshot_times_s, as in the paper's Figure 10");
  add_flag(app, "--video", r.video,
           "DIR/dig.mp4, one frame per snapshot with the force plot, at the snapshots' rate (real time when "
           "1/output.snapshot_interval_s is whole)");
  add_flag(app, "--force", r.force, "clear the earlier render's dig-NNNN.png, montage.png and dig.mp4 from DIR first");
  add_flag(app, "--verbose", r.verbose, "the GL backend, renderer and version");
}

}  // namespace

int render_command(const Args& args) {
  RenderCommandLine c;
  CLI::App app(kDescription, "bucketdem render");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  Request& request = c.request;
  for (const std::string& s : request.render_overrides)
    if (!s.starts_with("render.") || s.find('=') == std::string::npos)
      throw usage_error("--set " + s + ": only render.KEY=VALUE can be changed (the physics is the run's)");
  if (!request.snapshots && !request.video) request.snapshots = true;
  request.run_dir = c.run_dir;
  request.measured = c.measured;
  request.out_dir = c.out.empty() ? request.run_dir / "render" : std::filesystem::path(c.out);
  RunRedraw redraw(request);
  return redraw.run();
}

}  // namespace app
