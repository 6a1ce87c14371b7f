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
#include "app/analysis_command_support.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/measured_plot_samples.h"
#include "app/run_settings.h"
#include "app/frame_of_state.h"
#include "app/options.h"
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
#include "scene/input_error.h"
#include "scene/pile_scene.h"
#include "scene/planar_pose.h"
#include "scene/trajectory_settings.h"
#include "scene/vtk_particles.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kHelp = R"(usage: bucketdem render RUN_DIR [--out DIR] [--set render.KEY=VALUE ...]
                        [--measured M.csv] [--snapshots] [--video] [--verbose]

Draws a run again from the files it wrote (docs/run-output.md), without simulating:
the particles of every RUN_DIR/snapshots/dig-NNNN.vtp, the bucket at the pose
forces.csv records for that time, the bin and the view from the run's scene (the file
and overrides in run-request.txt) and its render: section (docs/rendering.md). Works
on a partial run: snapshots later than forces.csv's last row are skipped (no pose).

  --out DIR         where the images go (default RUN_DIR/render)
  --set render.KEY=VALUE
                    change a render key, e.g. --set render.camera=three_quarter
                    --set render.colour_by=speed --set render.width_px=640
                    (repeatable; only render.* keys: the physics is the run's)
  --measured M.csv  a measured record (its metadata M.meta.yaml beside it), drawn
                    dashed in the force plot, time 0 at its first contact
  --snapshots       DIR/dig-NNNN.png for every snapshot (render.snapshot_plot: with
                    the force plot) and DIR/montage.png of those nearest to
                    render.snapshot_times_s, as in the paper's Figure 10
  --video           DIR/dig.mp4, one frame per snapshot with the force plot, at the
                    snapshots' rate (real time when 1/output.snapshot_interval_s is whole)
                    (neither flag: --snapshots)
  --verbose         the GL backend, renderer and version

Exit codes: 0 done, 1 rendering or writing failed, 2 bad command line, 3 bad input
file (the message names it).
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
  std::string line;
  std::size_t line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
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
                                ": not a number: '" + cells[c] + "'");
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
  bool snapshots = false, video = false, verbose = false;
};

int render_run(const Request& request) {
  const auto clock_start = std::chrono::steady_clock::now();
  std::filesystem::path scene_file;
  std::vector<std::string> overrides = read_run_request(request.run_dir, scene_file);
  overrides.insert(overrides.end(), request.render_overrides.begin(), request.render_overrides.end());

  // the scene as the run read it (every section, so that a misspelt render key is caught)
  const scene::Config cfg = scene::Config::load(scene_file, overrides);
  const RunSettings run = read_run_settings(cfg);
  const scene::PileScene& ps = run.pile;
  const scene::Bucket& bucket = run.bucket;
  const scene::DigSettings& dig = run.dig;
  RenderOutputSettings settings = run.render;

  // the dig's model: the bin (gate removed) and the bucket, as run_scene builds it
  dem::Model model = ps.engine.model;
  const int bucket_body = int(model.bodies.size());
  model.bodies.push_back(bucket.body);
  dem::State bodies_only;
  dem::init_bodies(model, bodies_only);
  bodies_only.bodies[std::size_t(ps.bin.gate_body)].active = false;
  std::vector<dem::ConvexPolyhedron> prototypes;
  for (const dem::ParticleShape& s : model.shapes) prototypes.push_back(s.shape);

  const ForcesTable forces = read_forces_csv(request.run_dir / "forces.csv");
  std::vector<render::ForceSample> simulated;
  for (std::size_t i = 0; i < forces.time_s.size(); ++i)
    simulated.push_back({forces.time_s[i], forces.fx_N[i], forces.fz_N[i]});
  const std::vector<render::ForceSample> measured =
      request.measured.empty() ? std::vector<render::ForceSample>{} : measured_plot_samples(request.measured);
  const std::vector<SnapshotFile> snapshots = list_snapshots(request.run_dir);

  // one frame per snapshot; snapshot intervals over 1 s repeat it to keep real time
  const double interval_s = dig.snapshot_interval_s > 0 ? dig.snapshot_interval_s : 1.0;
  const int fps = std::max(1, int(std::lround(1.0 / interval_s)));
  const int repeats = std::max(1, int(std::lround(interval_s * fps)));

  // plot axes fixed for every frame: the whole record is known before the first one
  // (snapshot k was taken at dig time k x interval, within a step)
  double t0 = std::min({0.0, simulated.front().time_s, snapshots.front().index * interval_s - forces.contact_s});
  double t1 = simulated.back().time_s;
  if (!measured.empty()) t0 = std::min(t0, measured.front().time_s), t1 = std::max(t1, measured.back().time_s);
  std::array<double, 2> force_range = starting_plot_force_range_N(settings, model, bucket_body);
  force_range = render::grow_force_range_N(render::grow_force_range_N(force_range, simulated), measured);

  scene::create_output_folder(request.out_dir);
  render::Renderer& renderer = render::shared_renderer(settings.view.backend);
  if (request.verbose) std::printf("%s\n", render::describe_gl(renderer).c_str());
  const FrameOptions frame_options{bucket.mesh_file, bucket_body};

  std::optional<render::VideoWriter> video;
  if (request.video)
    video.emplace((request.out_dir / "dig.mp4").string(),
                  render::VideoSettings{settings.view.width_px, settings.view.height_px, fps, settings.video_crf});

  struct Written {
    double plot_time_s;
    std::filesystem::path png;
  };
  std::vector<Written> pngs;
  int skipped = 0;
  for (const SnapshotFile& file : snapshots) {
    const scene::ParticleSnapshotData particles = scene::read_particles_vtp(file.path, prototypes);
    const std::optional<scene::PlanarPose> pose = bucket_pose_at(forces, particles.time_s);
    if (!pose) {
      std::fprintf(stderr, "bucketdem render: %s: dig time %.3f s is beyond forces.csv (%.3f s): skipped\n",
                   file.path.string().c_str(), particles.time_s, forces.absolute_time_s.back());
      ++skipped;
      continue;
    }
    dem::State state = bodies_only;
    state.bodies[std::size_t(bucket_body)].pose = pose->to_pose();
    render::FrameScene frame = frame_of_state(model, state, frame_options);
    for (std::size_t i = 0; i < particles.positions_m.size(); ++i)
      frame.particles.push_back({particles.shape_ids[i], particles.positions_m[i], particles.orientations[i],
                                 particles.sizes_m[i], particles.speeds_m_s[i]});
    frame.time_s = particles.time_s - forces.contact_s;
    frame.simulated_forces = simulated;
    frame.measured_forces = measured;
    if (t1 > t0) frame.plot_time_range_s = std::array<double, 2>{t0, t1};
    frame.plot_force_range_N = force_range;

    render::RenderSettings with_plot = settings.view;
    render::RenderSettings snapshot_view = settings.view;
    if (!settings.snapshot_plot) snapshot_view.plot = render::PlotPlacement::none;
    std::optional<render::Image> plotted;
    if (video) {
      plotted = renderer.render(frame, with_plot);
      for (int k = 0; k < repeats; ++k) video->push(*plotted);
    }
    if (request.snapshots) {
      char name[32];
      std::snprintf(name, sizeof name, "dig-%04d.png", file.index);
      const std::filesystem::path png = request.out_dir / name;
      const bool same_view = settings.snapshot_plot || with_plot.plot == render::PlotPlacement::none;
      render::write_png(plotted && same_view ? *plotted : renderer.render(frame, snapshot_view), png.string());
      pngs.push_back({frame.time_s, png});
    }
  }
  const int drawn = int(snapshots.size()) - skipped;
  if (drawn == 0) {
    video.reset();  // a video of no frames is no output
    std::filesystem::remove(request.out_dir / "dig.mp4");
    throw scene::InputError((request.run_dir / "forces.csv").string() +
                            ": no snapshot lies within its times, nothing drawn");
  }
  if (video) video->finish();
  if (request.snapshots && !pngs.empty()) {
    // the panels nearest to the scene's snapshot times (the paper's T = 0, 4.4, ... 22 s),
    // within half the snapshots' spacing; none near: every snapshot
    std::vector<std::size_t> chosen;
    for (double t : settings.snapshot_times_s) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < pngs.size(); ++i)
        if (std::abs(pngs[i].plot_time_s - t) < std::abs(pngs[best].plot_time_s - t)) best = i;
      if (std::abs(pngs[best].plot_time_s - t) <= 0.5 * interval_s + 1e-9 &&
          std::find(chosen.begin(), chosen.end(), best) == chosen.end())
        chosen.push_back(best);
    }
    if (chosen.empty())
      for (std::size_t i = 0; i < pngs.size(); ++i) chosen.push_back(i);
    std::vector<render::Image> panels;
    for (std::size_t i : chosen) panels.push_back(render::read_png(pngs[i].png.string()));
    render::write_png(render::montage(panels, {.columns = settings.montage_columns}),
                      (request.out_dir / "montage.png").string());
  }
  std::printf("render: %d snapshot(s) of %s drawn in %.1f s", drawn, request.run_dir.string().c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count());
  if (request.snapshots) std::printf(", %s/dig-NNNN.png and montage.png", request.out_dir.string().c_str());
  if (video)
    std::printf(", %s/dig.mp4 (%d frames at %d fps)", request.out_dir.string().c_str(), video->frames_written(), fps);
  std::printf("\n");
  return kExitOk;
}

}  // namespace

int render_command(const Args& raw) {
  Args args = raw;
  Request request;
  request.render_overrides = take_repeated(args, "--set");
  const std::vector<std::string> positionals = take_positionals(args, {"--measured", "--out"});
  Options o(args, kHelp);
  if (o.help()) return kExitOk;
  request.measured = o.text("--measured", "");
  const std::string out = o.text("--out", "");
  request.snapshots = o.flag("--snapshots");
  request.video = o.flag("--video");
  request.verbose = o.flag("--verbose");
  if (!o.finish()) return kExitUsage;
  if (positionals.size() != 1)
    return std::fprintf(stderr, "bucketdem render: expected one RUN_DIR, got %zu (see --help)\n", positionals.size()),
           kExitUsage;
  for (const std::string& s : request.render_overrides)
    if (!s.starts_with("render.") || s.find('=') == std::string::npos)
      return std::fprintf(stderr,
                          "bucketdem render: --set %s: only render.KEY=VALUE can be changed (the physics is the run's)\n",
                          s.c_str()),
             kExitUsage;
  if (o.given("--out") && out.empty())
    return std::fprintf(stderr, "bucketdem render: --out needs a non-empty path\n"), kExitUsage;
  if (!request.snapshots && !request.video) request.snapshots = true;
  request.run_dir = positionals[0];
  request.out_dir = out.empty() ? request.run_dir / "render" : std::filesystem::path(out);
  return with_exit_codes("render", [&] { return render_run(request); });
}

}  // namespace app
