#include "app/run_scene.h"

#include <yaml-cpp/yaml.h>

#include <omp.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>

#include "app/engine_stats.h"
#include "app/measured_plot_samples.h"
#include "app/pile_cache.h"
#include "app/progress_line.h"
#include "app/run_cost.h"
#include "app/run_renderer.h"
#include "app/run_settings.h"
#include "app/test_bed.h"
#include "dem/state_hash.h"
#include "dem/step.h"
#include "scene/atomic_file.h"
#include "scene/binary_io.h"
#include "scene/bucket_settings.h"
#include "scene/checkpoint.h"
#include "scene/csv_trajectory.h"
#include "scene/dig_settings.h"
#include "scene/input_error.h"
#include "scene/json_value.h"
#include "scene/load_cell_recorder.h"
#include "scene/operator_model.h"
#include "scene/pile_scene.h"
#include "scene/trajectory_settings.h"
#include "scene/vtk_particles.h"
#include "scene/output_folder.h"

namespace app {
namespace {

using Clock = std::chrono::steady_clock;

// what a dig checkpoint holds besides the State (plain data)
struct DigProgress {
  scene::OperatorModel::Progress op;
  scene::LoadCellRecorder::Progress recorder;
  scene::PlanarPose start;
  double dig_start_s = 0.0;       // state time at the start of the dig
  double hold_since_s = -1.0;     // dig time the hold (or the CSV's end) began; < 0: not yet
  double particle_steps = 0.0;
  double wall_s = 0.0;            // wall time of the dig before this checkpoint
  std::int32_t snapshots = 0;
};

std::string dig_bytes(const DigProgress& p, const scene::OperatorModel* op, const scene::LoadCellRecorder& rec) {
  scene::BinaryWriter w;
  w.pod(p);
  w.vec(rec.rows());
  const std::vector<scene::PhaseSwitch> none;
  const auto& switches = op ? op->switches() : none;
  w.pod(static_cast<std::uint64_t>(switches.size()));
  for (const scene::PhaseSwitch& s : switches) {
    w.pod(s.time_s);
    w.pod(s.from);
    w.pod(s.to);
    w.text(s.reason);
  }
  return w.out;
}

void read_dig_bytes(const std::string& bytes, const std::filesystem::path& file, DigProgress& p,
                    std::vector<scene::LoadCellRow>& rows, std::vector<scene::PhaseSwitch>& switches) {
  scene::BinaryReader r{bytes, 0, file.string()};
  r.pod(p);
  r.vec(rows);
  std::uint64_t n = 0;
  r.pod(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    scene::PhaseSwitch s{};
    r.pod(s.time_s);
    r.pod(s.from);
    r.pod(s.to);
    r.text(s.reason);
    switches.push_back(s);
  }
}

scene::RecordedPhase recorded(scene::OperatorPhase p) {
  switch (p) {
    case scene::OperatorPhase::Push: return scene::RecordedPhase::push;
    case scene::OperatorPhase::RotateLift: return scene::RecordedPhase::rotate_lift;
    case scene::OperatorPhase::Hold: return scene::RecordedPhase::hold;
  }
  return scene::RecordedPhase::hold;
}

// x of the cutting edge that puts the bucket's front clearance_m in front of the
// particles that stand above its lowest point at the heights and width it sweeps. A
// particle's height there is its centroid +- half its size: grains that rolled out
// onto the floor below the bucket's floor plate do not push the start back.
double start_x_in_front_of_pile(const scene::Bucket& bucket, const scene::PlanarPose& start, double clearance_m,
                                const dem::State& state) {
  scene::PlanarPose at0 = start;
  at0.x_m = 0.0;
  const dem::Pose pose = at0.to_pose();
  double front_rel = -1e300, lo_z = 1e300, hi_z = -1e300, half_width = 0.0;
  for (const dem::Vec3& v : bucket.hull.vertices()) {
    const dem::Vec3 w = pose.to_world(v);
    front_rel = std::max(front_rel, w.x());
    lo_z = std::min(lo_z, w.z());
    hi_z = std::max(hi_z, w.z());
    half_width = std::max(half_width, std::abs(w.y()));
  }
  const dem::Particles& p = state.particles;
  double front = 1e300;
  for (size_t i = 0; i < p.size(); ++i) {
    const dem::Vec3& x = p.position_m[i];
    const double half = 0.5 * p.size_m[i];
    if (x.z() + half < lo_z || x.z() - half > hi_z || std::abs(x.y()) - half > half_width) continue;
    front = std::min(front, x.x() - p.size_m[i]);  // a whole size: every prototype's reach along x
  }
  if (front > 1e299)
    throw scene::InputError("trajectory.start: no particle at the heights the bucket sweeps; give start.x_m");
  return front - clearance_m - front_rel;
}

scene::JsonValue pile_json(const Pile& pile, const scene::PileScene& ps) {
  const scene::PileFigures& f = pile.figures;
  auto json = scene::JsonValue::object();
  json.set("height_m", f.height_m)
      .set("particles", f.particles)
      .set("slope_deg", f.slope.angle_deg)
      .set("slope_points", f.slope.points)
      .set("slope_rms_residual_m", f.slope.rms_residual_m)
      .set("bulk_unit_weight_kN_m3", f.bulk_unit_weight_kN_m3)
      .set("solid_fraction", f.solid_fraction)
      .set("drops", pile.protocol.batches)
      .set("removed_by_cut", pile.protocol.removed_by_cut)
      .set("removed_by_trim", pile.protocol.removed_by_trim)
      .set("unsettled_stages", pile.protocol.unsettled_stages)
      .set("seed", ps.seed)
      .set("key", scene::hex_key(ps.key))
      .set("cache_file", pile.cache_file.string())
      .set("generated", pile.generated)
      .set("generation_wall_s", pile.generation_wall_s)
      .set("simulated_time_s", pile.state.time_s);
  return json;
}

dem::State load_dig_checkpoint(const std::filesystem::path& file, std::uint64_t scene_hash, std::string* extra) {
  try {
    return scene::load_checkpoint(file, scene_hash, extra);
  } catch (const scene::CheckpointModelMismatch& e) {
    throw scene::InputError(std::string(e.what()) + " (was the scene edited since the run started?)");
  }
}

}  // namespace

RunResult run_scene(const RunOptions& options) {
  const Clock::time_point t_start = Clock::now();
  if (options.threads > 0) omp_set_num_threads(options.threads);
  std::filesystem::path scene_file = options.scene;
  std::vector<std::string> overrides = options.overrides;
  std::filesystem::path out = options.out_dir;
  if (options.resume) {
    if (out.empty()) throw scene::InputError("--resume needs the run directory");
    overrides = read_run_request(out, scene_file);
  } else if (out.empty()) {
    out = std::filesystem::path("output") / scene_file.stem();
  }

  // read everything before any work: a bad scene stops here
  const scene::Config cfg = scene::Config::load(scene_file, overrides);
  const RunSettings settings = read_run_settings(cfg);
  check_run_cost(settings, cfg, options.allow_long_run);
  const scene::PileScene& ps = settings.pile;
  const scene::Bucket& bucket = settings.bucket;
  const scene::TrajectorySettings& trajectory = settings.trajectory;
  const scene::DigSettings& dig = settings.dig;
  const RenderOutputSettings& render_settings = settings.render;
  std::optional<scene::CsvTrajectory> csv;
  if (trajectory.kind == "csv") csv = scene::CsvTrajectory::load(*trajectory.csv_file);
  const std::uint64_t scene_hash = app::scene_hash(cfg);
  std::vector<render::ForceSample> measured_forces;  // read now: bad data stops the run before any work
  if (!options.measured.empty()) measured_forces = measured_plot_samples(options.measured);

  // a damaged checkpoint is refused before the pile is made or read
  if (options.resume && std::filesystem::exists(out / "checkpoint.bin"))
    (void)load_dig_checkpoint(out / "checkpoint.bin", scene_hash, nullptr);
  scene::create_output_folder(out);
  if (!options.resume) write_run_request(out, scene_file, overrides);
  ProgressLine progress(options.progress);

  // the pile
  PileRequest pile_request{options.cache_dir, dig.checkpoint_interval_s, options.regenerate_pile};
  double render_wall_s = 0.0;
  std::optional<RunRenderer> pile_renderer;
  if (render_settings.enabled && render_settings.pile_video)
    pile_renderer.emplace(render_settings, out, "pile", std::filesystem::path{}, -1);
  const Pile pile = obtain_pile(ps, pile_request, progress, [&](const dem::State& s) {
    pile_renderer->after_step(ps.engine.model, s, s.time_s, s.time_s, {});
  }, pile_renderer.has_value());
  if (pile_renderer) {
    if (!pile.generated) progress.note("render: the pile came from the cache, so there is no pile video");
    pile_renderer->finish();
    render_wall_s += pile_renderer->wall_seconds();
  }
  scene::write_file_atomically(out / "pile.json", pile_json(pile, ps).dump() + "\n");
  if (options.pile_only) {
    progress.note("run: pile only, " + (out / "pile.json").string());
    RunResult pile_result;
    pile_result.out_dir = out;
    pile_result.wall_time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    return pile_result;
  }

  // the dig model: the pile's plus the bucket
  dem::Model model = ps.engine.model;
  const int bucket_body = static_cast<int>(model.bodies.size());
  model.bodies.push_back(bucket.body);
  const double force_scale = ps.pile.half_domain ? 2.0 : 1.0;

  dem::State state;
  DigProgress dp;
  std::vector<scene::LoadCellRow> rows;
  std::vector<scene::PhaseSwitch> switches;
  const std::filesystem::path checkpoint = out / "checkpoint.bin";
  const bool resuming = options.resume && std::filesystem::exists(checkpoint);
  if (resuming) {
    std::string extra;
    state = load_dig_checkpoint(checkpoint, scene_hash, &extra);
    scene::check_checkpoint_fits_model(state, model, checkpoint);
    read_dig_bytes(extra, checkpoint, dp, rows, switches);
    progress.note("dig: resuming from " + checkpoint.string() + " at dig time " +
                  std::to_string(state.time_s - dp.dig_start_s) + " s");
  } else {
    state = pile.state;
    dem::BodyState b;
    b.part_force_N.assign(bucket.body.parts.size(), dem::Vec3::Zero());
    b.part_torque_N_m.assign(bucket.body.parts.size(), dem::Vec3::Zero());
    state.bodies.push_back(b);
    state.neighbours.valid = false;
    for (auto& v : state.particles.velocity_m_s) v.setZero();
    for (auto& l : state.particles.angular_momentum_kg_m2_s) l.setZero();
    dp.dig_start_s = state.time_s;
    if (csv) {
      dp.start = csv->pose_at(0.0);
    } else {
      dp.start = trajectory.start;
      if (trajectory.start_x_auto)
        dp.start.x_m = start_x_in_front_of_pile(bucket, trajectory.start, trajectory.start_clearance_m, state);
    }
    dp.op = scene::OperatorModel(trajectory.operator_settings, dp.start).progress();
    dp.recorder = scene::LoadCellRecorder(dp.dig_start_s, dig.sample_interval_s, force_scale).progress();
  }
  std::optional<scene::OperatorModel> op;
  if (!csv) {
    op.emplace(trajectory.operator_settings, dp.start);
    op->restore(dp.op, switches);
  }
  scene::LoadCellRecorder recorder(dp.recorder, rows);
  dem::BodyState& body = state.bodies[static_cast<size_t>(bucket_body)];
  scene::PlanarPose pose = op ? op->pose() : csv->pose_at(state.time_s - dp.dig_start_s);
  // a resumed run keeps the checkpoint's pose, the one the loop set: the trajectory's pose
  // at (time - start) may differ from it in the last bit from the loop's (t + dt)
  if (!resuming) body.pose = pose.to_pose();

  EngineStats engine(state);  // from here: the dig
  const auto save_outputs = [&](bool complete, double wall_s) {
    recorder.save_csv(out / "forces.csv");
    auto json = scene::JsonValue::object();
    auto list = scene::JsonValue::array();
    for (const std::string& o : overrides) list.push(o);
    auto sw = scene::JsonValue::array();
    if (op)
      for (const scene::PhaseSwitch& s : op->switches())
        sw.push(scene::JsonValue::object()
                    .set("time_s", s.time_s - std::max(0.0, recorder.first_contact_s()))
                    .set("absolute_time_s", s.time_s)
                    .set("from", scene::phase_name(s.from))
                    .set("to", scene::phase_name(s.to))
                    .set("reason", s.reason));
    const double dig_s = state.time_s - dp.dig_start_s;
    json.set("scene", std::filesystem::absolute(scene_file).string())
        .set("scene_hash", scene::hex_key(scene_hash))
        .set("overrides", list)
        .set("complete", complete)
        .set("seed", ps.seed)
        .set("version", BUCKETDEM_VERSION)
        .set("threads", omp_get_max_threads())
        .set("dt_s", model.dt_s)
        .set("steps", state.step)
        .set("particles", static_cast<int>(state.particles.size()))
        .set("dig_time_s", dig_s)
        .set("wall_time_s", wall_s)
        .set("dig_wall_time_s", dp.wall_s)
        .set("particle_steps_per_s", dp.wall_s > 0 ? dp.particle_steps / dp.wall_s : 0.0)
        .set("wall_s_per_simulated_s", dig_s > 0 ? dp.wall_s / dig_s : 0.0)
        .set("engine", engine.figures(state).json())
        .set("state_hash", scene::hex_key(dem::state_hash(state)))
        .set("first_contact_time_s", recorder.first_contact_s())
        .set("render_wall_time_s", render_wall_s)
        .set("half_domain", ps.pile.half_domain)
        .set("trajectory", trajectory.kind)
        .set("start_pose", scene::JsonValue::object()
                               .set("x_m", dp.start.x_m)
                               .set("z_m", dp.start.z_m)
                               .set("pitch_deg", dp.start.pitch_rad * 180.0 / 3.141592653589793))
        .set("operator_switches", sw)
        .set("pile", pile_json(pile, ps))
        .set("measured_metadata", scene::JsonValue::object()
                                      .set("pile_height_m", ps.pile.height_m)
                                      .set("initial_elevation_m", dp.start.z_m)
                                      .set("slope_angle_deg", pile.figures.slope.angle_deg)
                                      .set("bulk_unit_weight_kN_m3", pile.figures.bulk_unit_weight_kN_m3));
    scene::write_file_atomically(out / "run.json", json.dump() + "\n");
  };

  const std::vector<dem::ConvexPolyhedron> prototypes = [&] {
    std::vector<dem::ConvexPolyhedron> v;
    for (const dem::ParticleShape& s : model.shapes) v.push_back(s.shape);
    return v;
  }();
  const auto snapshot = [&] {
    const dem::Particles& p = state.particles;
    char name[32];
    std::snprintf(name, sizeof name, "dig-%04d.vtp", dp.snapshots);
    scene::create_output_folder(out / "snapshots");
    scene::write_particles_vtp(out / "snapshots" / name,
                               {state.time_s - dp.dig_start_s, p.position_m, p.orientation, p.size_m, p.shape,
                                p.velocity_m_s, prototypes});
    ++dp.snapshots;
  };

  std::optional<RunRenderer> renderer;
  if (render_settings.enabled) renderer.emplace(render_settings, out, "dig", bucket.mesh_file, bucket_body);
  if (renderer && !measured_forces.empty()) renderer->set_measured_forces(measured_forces);
  std::vector<render::ForceSample> plot_forces;
  const auto refresh_plot = [&] {
    plot_forces.clear();
    const double zero_s = std::max(0.0, recorder.first_contact_s());
    for (const scene::LoadCellRow& r : recorder.rows())
      plot_forces.push_back({r.absolute_time_s - zero_s, r.fx_N, r.fz_N});
  };
  refresh_plot();
  bool contact_known = recorder.first_contact_s() >= 0.0;

  const Clock::time_point dig_clock = Clock::now();
  const double wall_before = dp.wall_s;
  Clock::time_point last_checkpoint = dig_clock, speed_clock = dig_clock;
  double speed = 0.0, steps_since = 0.0;
  const double end_s = csv ? std::min(dig.duration_s, csv->end_time_s() + dig.hold_s) : dig.duration_s;
  while (true) {
    const double t = state.time_s - dp.dig_start_s;
    if (dig.snapshot_interval_s > 0 && t + 1e-9 >= dp.snapshots * dig.snapshot_interval_s) snapshot();
    if (t + 1e-9 >= end_s) break;
    if (op && dp.hold_since_s >= 0.0 && t - dp.hold_since_s + 1e-9 >= dig.hold_s) break;
    scene::PlanarVelocity velocity;
    scene::RecordedPhase phase = scene::RecordedPhase::prescribed;
    if (op) {
      const scene::OperatorCommand c = op->step(model.dt_s, recorder.last_horizontal_force_N());
      velocity = c.velocity;
      pose = c.pose;
      phase = recorded(c.phase);
      if (c.phase == scene::OperatorPhase::Hold && dp.hold_since_s < 0.0) dp.hold_since_s = t;
    } else {
      velocity = csv->velocity_at(t);
      pose = csv->pose_at(t + model.dt_s);
    }
    body.velocity_m_s = velocity.linear_m_s();
    body.angular_velocity_rad_s = velocity.angular_rad_s();
    dem::step(model, state);
    body.pose = pose.to_pose();  // the trajectory's pose, not the integrated one: no drift
    if (recorder.after_step(state, bucket_body, bucket, pose, phase)) {
      engine.sample(state);
      if (!contact_known && recorder.first_contact_s() >= 0.0) {
        contact_known = true;
        refresh_plot();  // every earlier sample moves to negative time
      } else {
        const scene::LoadCellRow& r = recorder.rows().back();
        plot_forces.push_back({r.absolute_time_s - std::max(0.0, recorder.first_contact_s()), r.fx_N, r.fz_N});
      }
    }
    if (renderer) {
      const double since_contact_s = contact_known ? state.time_s - dp.dig_start_s - recorder.first_contact_s() : -1e-6;
      renderer->after_step(model, state, state.time_s - dp.dig_start_s, since_contact_s, plot_forces);
    }
    dp.particle_steps += static_cast<double>(state.particles.size());
    steps_since += static_cast<double>(state.particles.size());

    const Clock::time_point now = Clock::now();
    if (state.step % 20 == 0) {
      const double wall = std::chrono::duration<double>(now - speed_clock).count();
      if (wall > 1.0) {
        speed = steps_since / wall;
        steps_since = 0.0;
        speed_clock = now;
      }
      const std::string stage = op ? std::string("dig ") + scene::phase_name(op->phase()) : "dig csv";
      progress.update(stage, t, t / end_s, speed);
    }
    if (std::chrono::duration<double>(now - last_checkpoint).count() >= dig.checkpoint_interval_s) {
      dp.wall_s = wall_before + std::chrono::duration<double>(now - dig_clock).count();
      if (op) dp.op = op->progress();
      dp.recorder = recorder.progress();
      scene::save_checkpoint(checkpoint, state, scene_hash, dig_bytes(dp, op ? &*op : nullptr, recorder));
      save_outputs(false, std::chrono::duration<double>(now - t_start).count());
      last_checkpoint = now;
    }
  }
  if (renderer) {
    renderer->finish();
    render_wall_s += renderer->wall_seconds();
  }
  dp.wall_s = wall_before + std::chrono::duration<double>(Clock::now() - dig_clock).count();
  progress.finish();
  RunResult result;
  result.out_dir = out;
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  result.particle_steps_per_s = dp.wall_s > 0 ? dp.particle_steps / dp.wall_s : 0.0;
  result.particles = static_cast<int>(state.particles.size());
  result.dig_simulated_s = state.time_s - dp.dig_start_s;
  result.dig_wall_s = dp.wall_s;
  result.dig_particle_steps = dp.particle_steps;
  result.dt_s = model.dt_s;
  result.engine = engine.figures(state);
  result.state_hash = dem::state_hash(state);
  save_outputs(true, result.wall_time_s);
  std::filesystem::remove(checkpoint);
  progress.note("run: done, " + (out / "forces.csv").string() + " (" + std::to_string(recorder.rows().size()) +
                " rows), " + (out / "run.json").string());
  return result;
}

bool run_complete_for(const RunOptions& options) {
  const std::filesystem::path& dir = options.out_dir;
  if (!std::filesystem::exists(dir / kRunRequestFile) || !std::filesystem::exists(dir / "forces.csv")) return false;
  YAML::Node run;  // run.json: JSON is a subset of YAML
  try {
    run = YAML::LoadFile((dir / "run.json").string());
  } catch (const YAML::Exception&) {
    return false;  // missing or cut short: not a finished run
  }
  if (!run.IsMap() || !run["complete"] || !run["complete"].as<bool>(false)) return false;  // written last
  std::filesystem::path scene_file;
  const std::vector<std::string> overrides = read_run_request(dir, scene_file);
  if (scene_file != std::filesystem::absolute(options.scene) || overrides != options.overrides) return false;
  // the same request is not the same run if the scene file was edited since, or the engine
  // changed what it makes of it (the pile's key holds the pile recipe, bumped with the engine)
  const scene::Config cfg = scene::Config::load(scene_file, overrides);
  const YAML::Node pile = run["pile"];
  return run["scene_hash"] && run["scene_hash"].as<std::string>("") == scene::hex_key(scene_hash(cfg)) &&
         pile.IsMap() && pile["key"] && pile["key"].as<std::string>("") == scene::hex_key(read_run_settings(cfg).pile.key);
}

bool resumed_run_is_complete(const RunOptions& options) {
  RunOptions recorded = options;
  recorded.overrides = read_run_request(options.out_dir, recorded.scene);
  return run_complete_for(recorded);
}

std::uint64_t scene_hash(const scene::Config& cfg) { return dem::text_hash(cfg.canonical_text()); }

}  // namespace app
