#include "app/run_scene.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include "app/dig_window.h"
#include "app/engine_stats.h"
#include "app/kill_hook.h"
#include "app/measured_plot_samples.h"
#include "app/output_space.h"
#include "app/pile_cache.h"
#include "app/progress_line.h"
#include "app/run_cost.h"
#include "app/run_renderer.h"
#include "app/run_settings.h"
#include "app/speed_meter.h"
#include "app/test_bed.h"
#include "dem/state_hash.h"
#include "scene/atomic_file.h"
#include "scene/binary_io.h"
#include "scene/bucket_settings.h"
#include "scene/checkpoint.h"
#include "scene/contact_network.h"
#include "scene/csv_trajectory.h"
#include "scene/dig_settings.h"
#include "scene/input_error.h"
#include "scene/json_file.h"
#include "scene/load_cell_recorder.h"
#include "scene/operator_model.h"
#include "scene/pile_scene.h"
#include "scene/trajectory_settings.h"
#include "scene/pvd_collection.h"
#include "scene/run_driver.h"
#include "scene/vtk_contacts.h"
#include "scene/vtk_particles.h"
#include "scene/vtk_tool.h"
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
  EngineCounts engine;            // run.json's engine counts so far
  std::int32_t snapshots = 0;
};

// the dig's part of a checkpoint starts with its layout's tag: a checkpoint of a build whose
// DigProgress differs is refused, not misread (2: with the engine's counts)
constexpr char kDigLayout[8] = {'D', 'I', 'G', 'P', 'R', 'O', 'G', '2'};

std::string dig_bytes(const DigProgress& p, const scene::OperatorModel* op, const scene::LoadCellRecorder& rec) {
  scene::BinaryWriter w;
  for (char c : kDigLayout) w.pod(c);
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
  char layout[sizeof kDigLayout] = {};
  for (char& c : layout) r.pod(c);
  if (std::memcmp(layout, kDigLayout, sizeof kDigLayout) != 0)
    throw scene::InputError(file.string() + ": the dig's progress in this checkpoint has another layout (written by "
                            "another build of bucketdem): it cannot be resumed by this one");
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

scene::Json pile_json(const Pile& pile, const scene::PileScene& ps) {
  const scene::PileFigures& f = pile.figures;
  auto json = scene::Json::object();
  json["height_m"] = f.height_m;
  json["particles"] = f.particles;
  json["slope_deg"] = f.slope.angle_deg;
  json["slope_points"] = f.slope.points;
  json["slope_rms_residual_m"] = f.slope.rms_residual_m;
  auto profile = scene::Json::array();
  for (const scene::SurfacePoint& q : f.profile) profile.push_back({q.x_m, q.z_m});
  json["surface_profile_m"] = profile;
  json["bulk_unit_weight_kN_m3"] = f.bulk_unit_weight_kN_m3;
  json["solid_fraction"] = f.solid_fraction;
  json["drops"] = pile.protocol.batches;
  json["removed_by_cut"] = pile.protocol.removed_by_cut;
  json["removed_by_trim"] = pile.protocol.removed_by_trim;
  json["unsettled_stages"] = pile.protocol.unsettled_stages;
  json["seed"] = ps.seed;
  json["key"] = scene::hex_key(ps.key);
  json["cache_file"] = pile.cache_file.string();
  json["generated"] = pile.generated;
  json["generation_wall_s"] = pile.generation_wall_s;
  json["simulated_time_s"] = pile.state.time_s;
  return json;
}

// the scene file, overrides and run directory of a request (a --resume reads them from the run)
struct RunRequest {
  std::filesystem::path scene_file;
  std::vector<std::string> overrides;
  std::filesystem::path out;
};

RunRequest resolve_request(const RunOptions& options) {
  RunRequest r{options.scene, options.overrides, options.out_dir};
  if (options.resume) {
    if (r.out.empty()) throw scene::InputError("--resume needs the run directory");
    r.overrides = read_run_request(r.out, r.scene_file);
  } else if (r.out.empty()) {
    r.out = std::filesystem::path("output") / r.scene_file.stem();
  }
  return r;
}

// everything a run reads before any work: a bad scene or bad data stops it here
struct LoadedScene {
  RunSettings settings;
  std::optional<scene::CsvTrajectory> csv;
  std::uint64_t scene_hash = 0;
  std::vector<render::ForceSample> measured_forces;  // drawn in the live force plot
};

LoadedScene load_scene(const RunOptions& options, const RunRequest& request) {
  const scene::Config cfg = scene::Config::load(request.scene_file, request.overrides);
  RunSettings settings = read_run_settings(cfg);
  check_run_cost(settings, cfg, options.allow_long_run);
  std::optional<scene::CsvTrajectory> csv;
  if (settings.trajectory.kind == "csv") csv = scene::CsvTrajectory::load(*settings.trajectory.csv_file);
  const std::uint64_t hash = app::scene_hash(cfg);
  std::vector<render::ForceSample> measured_forces;
  if (!options.measured.empty()) measured_forces = measured_plot_samples(options.measured);
  return {std::move(settings), std::move(csv), hash, std::move(measured_forces)};
}

// The pile, from the cache or made (with its video when asked for); adds the video's render
// time to render_wall_s
Pile make_pile(const RunOptions& options, const RunSettings& settings, const std::filesystem::path& out,
               ProgressLine& progress, double& render_wall_s) {
  const scene::PileScene& ps = settings.pile;
  const RenderOutputSettings& render_settings = settings.render;
  PileRequest pile_request{options.cache_dir, settings.dig.checkpoint_interval_s, options.regenerate_pile};
  std::optional<RunRenderer> pile_renderer;
  if (render_settings.enabled && render_settings.pile_video)
    pile_renderer.emplace(render_settings, out, "pile", std::filesystem::path{}, -1);
  PileHooks hooks;
  if (pile_renderer) {
    hooks.after_step = [&](const dem::State& s) {
      pile_renderer->after_step(ps.engine.model, s, s.time_s, s.time_s, {});
    };
    hooks.on_resume = [&](const dem::State& s) { pile_renderer->resume_after(s.time_s, s.time_s); };
    hooks.after_checkpoint = [&](const dem::State&) { pile_renderer->checkpoint_taken(); };
  }
  Pile pile = obtain_pile(ps, pile_request, progress, hooks);
  if (pile_renderer) {
    if (!pile.generated) progress.note("render: the pile came from the cache, so there is no pile video");
    pile_renderer->finish();
    render_wall_s += pile_renderer->wall_seconds();
  }
  return pile;
}

// where a dig starts: its State, its progress and the records made so far
struct DigStart {
  dem::State state;
  DigProgress progress;
  std::vector<scene::LoadCellRow> rows;
  std::vector<scene::PhaseSwitch> switches;
  bool resumed = false;
};

// the pile at rest with the bucket added at its start pose
DigStart fresh_dig(const Pile& pile, const RunSettings& settings, const std::optional<scene::CsvTrajectory>& csv,
                   double force_scale) {
  const scene::Bucket& bucket = settings.bucket;
  const scene::TrajectorySettings& trajectory = settings.trajectory;
  DigStart start;
  dem::State& state = start.state;
  DigProgress& dp = start.progress;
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
  dp.recorder = scene::LoadCellRecorder(dp.dig_start_s, settings.dig.sample_interval_s, force_scale).progress();
  return start;
}

dem::State load_dig_checkpoint(const std::filesystem::path& file, std::uint64_t scene_hash, std::string* extra) {
  try {
    return scene::load_checkpoint(file, scene_hash, extra);
  } catch (const scene::CheckpointModelMismatch& e) {
    throw scene::InputError(std::string(e.what()) + " (was the scene edited since the run started?)");
  }
}

dem::Model dig_model(const RunSettings& settings) {
  dem::Model model = settings.pile.engine.model;
  model.bodies.push_back(settings.bucket.body);
  return model;
}

DigStart resumed_dig(const std::filesystem::path& checkpoint, const LoadedScene& loaded, ProgressLine& progress) {
  DigStart start;
  start.resumed = true;
  std::string extra;
  start.state = load_dig_checkpoint(checkpoint, loaded.scene_hash, &extra);
  scene::check_checkpoint_fits_model(start.state, dig_model(loaded.settings), checkpoint);
  read_dig_bytes(extra, checkpoint, start.progress, start.rows, start.switches);
  progress.note("dig: resuming from " + checkpoint.string() + " at dig time " +
                std::to_string(start.state.time_s - start.progress.dig_start_s) + " s");
  return start;
}

// snapshots/SERIES-NNNN.vtp's name
std::string snapshot_name(const std::string& series, int index) {
  std::string digits = std::to_string(index);
  if (digits.size() < 4) digits.insert(0, 4 - digits.size(), '0');
  return series + "-" + digits + ".vtp";
}

// What a dig's loop hands its hooks and writes into run.json, besides the State
struct RunContext {
  const RunRequest& request;
  const LoadedScene& scene;
  const Pile& pile;
  ProgressLine& progress;
  Clock::time_point t_start;
  double render_wall_s = 0.0;
};

// The dig: the bucket driven by the operator model or the CSV trajectory through the pile,
// a scene::RunDriver stage (command the bucket, step the engine, hold the bucket on its
// pose) with hooks after each step (record the load cells, render, report progress,
// checkpoint, snapshot). Built on a fresh or resumed start; run() steps it to its end and
// writes forces.csv and run.json.
class DigRun {
 public:
  DigRun(RunContext& context, DigStart start);
  DigRun(const DigRun&) = delete;
  DigRun& operator=(const DigRun&) = delete;

  RunResult run();

 private:
  double dig_time_s() const { return state_.time_s - dp_.dig_start_s; }
  double since_contact_s() const;
  bool finished(double t) const;
  void command_bucket();
  void hold_pose();
  void record();
  void render_frame();
  void count_steps();
  void report_progress();
  void checkpoint_if_due();
  void checkpoint(Clock::time_point now);
  void snapshot_if_due();
  void snapshot();
  void refresh_plot();
  void save_outputs(bool complete, double wall_s);
  RunResult finish();

  RunContext& context_;
  const RunSettings& settings_;
  const scene::Bucket& bucket_;
  const scene::DigSettings& dig_;
  const std::optional<scene::CsvTrajectory>& csv_;
  dem::Model model_;  // the pile's plus the bucket
  const int bucket_body_;
  dem::State state_;
  DigProgress dp_;
  std::optional<scene::OperatorModel> op_;  // none: the CSV trajectory
  scene::LoadCellRecorder recorder_;
  scene::PlanarPose pose_;                // the bucket's after this step
  double step_start_s_ = 0.0;             // dig time at this step's start
  scene::RecordedPhase step_phase_ = scene::RecordedPhase::prescribed;  // the operator's in this step
  EngineStats engine_;
  std::vector<dem::ConvexPolyhedron> prototypes_;  // for the snapshots
  std::vector<double> snapshot_times_s_;  // dig time of each snapshot so far (the .pvd's)
  std::optional<RunRenderer> renderer_;
  std::vector<render::ForceSample> plot_forces_;  // the live plot's, zeroed at the first contact
  bool contact_known_ = false;
  const std::filesystem::path checkpoint_;
  const double end_s_;
  std::optional<double> kill_at_s_;  // the test hook's dig time (kill_hook.h); none: not killed
  // the dig's clocks (set as the loop starts): its wall time before this process, the loop's
  // start, the last checkpoint's; the progress line's speed meter
  const double wall_before_;
  Clock::time_point dig_clock_, last_checkpoint_;
  SpeedMeter speed_;
};

DigRun::DigRun(RunContext& context, DigStart start)
    : context_(context),
      settings_(context.scene.settings),
      bucket_(settings_.bucket),
      dig_(settings_.dig),
      csv_(context.scene.csv),
      model_(dig_model(settings_)),
      bucket_body_(static_cast<int>(model_.bodies.size()) - 1),
      state_(std::move(start.state)),
      dp_(start.progress),
      recorder_(dp_.recorder, std::move(start.rows)),
      engine_(state_, dp_.engine),
      checkpoint_(context.request.out / "checkpoint.bin"),
      end_s_(csv_ ? std::min(dig_.duration_s, csv_->end_time_s() + dig_.hold_s) : dig_.duration_s),
      kill_at_s_(kill_at_dig_time_s()),
      wall_before_(dp_.wall_s) {
  if (!csv_) {
    op_.emplace(settings_.trajectory.operator_settings, dp_.start);
    op_->restore(dp_.op, start.switches);
  }
  pose_ = op_ ? op_->pose() : csv_->pose_at(state_.time_s - dp_.dig_start_s);
  // a resumed run keeps the checkpoint's pose, the one the loop set: the trajectory's pose
  // at (time - start) may differ from it in the last bit from the loop's (t + dt)
  if (!start.resumed) state_.bodies[static_cast<size_t>(bucket_body_)].pose = pose_.to_pose();
  for (const dem::ParticleShape& s : model_.shapes) prototypes_.push_back(s.shape);
  // a resumed run's collections go on from the snapshots it made before
  for (int k = 0; k < dp_.snapshots; ++k)
    snapshot_times_s_.push_back(
        scene::read_vtp_time(context.request.out / "snapshots" / snapshot_name("dig", k)));
  const RenderOutputSettings& render_settings = settings_.render;
  if (render_settings.enabled)
    renderer_.emplace(with_dig_window(render_settings, settings_, dp_.start), context.request.out, "dig",
                      bucket_.mesh_file, bucket_body_);
  if (renderer_ && !context.scene.measured_forces.empty()) renderer_->set_measured_forces(context.scene.measured_forces);
  refresh_plot();
  contact_known_ = recorder_.first_contact_s() >= 0.0;
  if (renderer_ && start.resumed) renderer_->resume_after(dig_time_s(), since_contact_s());
}

RunResult DigRun::run() {
  dig_clock_ = last_checkpoint_ = Clock::now();
  speed_.start(dig_clock_);
  // a run resumed past the hook's time is not killed again
  if (kill_at_s_ && dig_time_s() + 1e-9 >= *kill_at_s_) kill_at_s_.reset();
  scene::RunDriver driver({{"dig", &model_, [this](dem::State&) { return finished(dig_time_s()); },
                            [this](dem::State&) { command_bucket(); }, [this](dem::State&) { hold_pose(); }}});
  driver.add_hook([this](const dem::State&) { record(); });
  driver.add_hook([this](const dem::State&) { render_frame(); });
  driver.add_hook([this](const dem::State&) { count_steps(); });
  driver.add_hook([this](const dem::State&) { report_progress(); });
  driver.add_hook([this](const dem::State&) { checkpoint_if_due(); });
  driver.add_hook([this](const dem::State&) { snapshot_if_due(); });
  snapshot_if_due();  // at the dig's start (resumed: the one due at the checkpoint's time)
  driver.run(state_);
  return finish();
}

// at the dig's end, or (operator model) once the hold has lasted dig.hold_s
bool DigRun::finished(double t) const {
  if (t + 1e-9 >= end_s_) return true;
  return op_ && dp_.hold_since_s >= 0.0 && t - dp_.hold_since_s + 1e-9 >= dig_.hold_s;
}

// the bucket's velocity for this step and (in pose_) its pose after it
void DigRun::command_bucket() {
  const double t = step_start_s_ = dig_time_s();
  scene::PlanarVelocity velocity;
  step_phase_ = scene::RecordedPhase::prescribed;
  if (op_) {
    const scene::OperatorCommand c = op_->step(model_.dt_s, recorder_.last_horizontal_force_N());
    velocity = c.velocity;
    pose_ = c.pose;
    step_phase_ = recorded(c.phase);
    if (c.phase == scene::OperatorPhase::Hold && dp_.hold_since_s < 0.0) dp_.hold_since_s = t;
  } else {
    velocity = csv_->velocity_at(t);
    pose_ = csv_->pose_at(t + model_.dt_s);
  }
  dem::BodyState& body = state_.bodies[static_cast<size_t>(bucket_body_)];
  body.velocity_m_s = velocity.linear_m_s();
  body.angular_velocity_rad_s = velocity.angular_rad_s();
}

// the trajectory's pose, not the integrated one: no drift
void DigRun::hold_pose() { state_.bodies[static_cast<size_t>(bucket_body_)].pose = pose_.to_pose(); }

// the load cells' row when one is due, with the engine's sample and the live plot's point
void DigRun::record() {
  if (!recorder_.after_step(state_, bucket_body_, bucket_, pose_, step_phase_)) return;
  engine_.sample(state_);
  if (!contact_known_ && recorder_.first_contact_s() >= 0.0) {
    contact_known_ = true;
    refresh_plot();  // every earlier sample moves to negative time
  } else {
    const scene::LoadCellRow& r = recorder_.rows().back();
    plot_forces_.push_back({r.absolute_time_s - std::max(0.0, recorder_.first_contact_s()), r.fx_N, r.fz_N});
  }
}

void DigRun::refresh_plot() {
  plot_forces_.clear();
  const double zero_s = std::max(0.0, recorder_.first_contact_s());
  for (const scene::LoadCellRow& r : recorder_.rows()) plot_forces_.push_back({r.absolute_time_s - zero_s, r.fx_N, r.fz_N});
}

void DigRun::render_frame() {
  if (!renderer_) return;
  renderer_->after_step(model_, state_, dig_time_s(), since_contact_s(), plot_forces_);
}

// the renderer's plot time: since the first contact, just below 0 before it
double DigRun::since_contact_s() const {
  return contact_known_ ? state_.time_s - dp_.dig_start_s - recorder_.first_contact_s() : -1e-6;
}

void DigRun::count_steps() {
  dp_.particle_steps += static_cast<double>(state_.particles.size());
  speed_.count(static_cast<double>(state_.particles.size()));
}

// the progress line every 20 steps, with the step's start time
void DigRun::report_progress() {
  if (state_.step % 20 != 0) return;
  const double t = step_start_s_;
  const std::string stage = op_ ? std::string("dig ") + scene::phase_name(op_->phase()) : "dig csv";
  context_.progress.update(stage, t, t / end_s_, speed_.particle_steps_per_s(Clock::now()));
}

// a checkpoint, forces.csv and run.json (not complete) every dig.checkpoint_interval_s of wall time
// (the test hook: at its dig time, a checkpoint and SIGKILL)
void DigRun::checkpoint_if_due() {
  const Clock::time_point now = Clock::now();
  if (kill_at_s_ && dig_time_s() + 1e-9 >= *kill_at_s_) {
    checkpoint(now);
    kill_this_process();
  }
  if (std::chrono::duration<double>(now - last_checkpoint_).count() >= dig_.checkpoint_interval_s) checkpoint(now);
}

void DigRun::checkpoint(Clock::time_point now) {
  dp_.wall_s = wall_before_ + std::chrono::duration<double>(now - dig_clock_).count();
  if (op_) dp_.op = op_->progress();
  dp_.recorder = recorder_.progress();
  dp_.engine = engine_.counts();
  scene::save_checkpoint(checkpoint_, state_, context_.scene.scene_hash, dig_bytes(dp_, op_ ? &*op_ : nullptr, recorder_));
  if (renderer_) renderer_->checkpoint_taken();
  save_outputs(false, std::chrono::duration<double>(now - context_.t_start).count());
  last_checkpoint_ = now;
}

void DigRun::snapshot_if_due() {
  if (dig_.snapshot_interval_s > 0 && dig_time_s() + 1e-9 >= dp_.snapshots * dig_.snapshot_interval_s) snapshot();
}

// snapshots/dig-NNNN.vtp (the grains), contacts-NNNN.vtp (the contact network) and
// bucket-NNNN.vtp, and the three series' .pvd collections with the dig times
void DigRun::snapshot() {
  const dem::Particles& p = state_.particles;
  const double time_s = state_.time_s - dp_.dig_start_s;
  const std::filesystem::path folder = context_.request.out / "snapshots";
  scene::create_output_folder(folder);
  const scene::ContactNetwork network = scene::contact_network(model_, state_);
  scene::write_particles_vtp(folder / snapshot_name("dig", dp_.snapshots),
                             {time_s, p.position_m, p.orientation, p.size_m, p.shape, p.velocity_m_s, prototypes_,
                              network.angular_velocity_rad_s, network.contact_force_N});
  scene::write_contacts_vtp(folder / snapshot_name("contacts", dp_.snapshots), time_s, network, p.position_m);
  const std::size_t bucket = static_cast<std::size_t>(bucket_body_);
  scene::write_tool_vtp(folder / snapshot_name("bucket", dp_.snapshots), time_s, model_.bodies[bucket],
                        state_.bodies[bucket]);
  snapshot_times_s_.push_back(time_s);
  for (const char* series : {"dig", "contacts", "bucket"}) {
    std::vector<scene::CollectionEntry> entries;
    for (std::size_t k = 0; k < snapshot_times_s_.size(); ++k)
      entries.push_back({snapshot_times_s_[k], snapshot_name(series, static_cast<int>(k))});
    scene::write_pvd(folder / (std::string(series) + ".pvd"), entries);
  }
  ++dp_.snapshots;
}

void DigRun::save_outputs(bool complete, double wall_s) {
  const RunRequest& request = context_.request;
  const scene::PileScene& ps = settings_.pile;
  const Pile& pile = context_.pile;
  recorder_.save_csv(request.out / "forces.csv");
  auto json = scene::Json::object();
  auto list = scene::Json::array();
  for (const std::string& o : request.overrides) list.push_back(o);
  auto sw = scene::Json::array();
  if (op_)
    for (const scene::PhaseSwitch& s : op_->switches())
      sw.push_back(scene::Json{{"time_s", s.time_s - std::max(0.0, recorder_.first_contact_s())},
                               {"absolute_time_s", s.time_s},
                               {"from", scene::phase_name(s.from)},
                               {"to", scene::phase_name(s.to)},
                               {"reason", s.reason}});
  const double dig_s = state_.time_s - dp_.dig_start_s;
  json["scene"] = std::filesystem::absolute(request.scene_file).string();
  json["scene_hash"] = scene::hex_key(context_.scene.scene_hash);
  json["overrides"] = list;
  json["complete"] = complete;
  json["seed"] = ps.seed;
  json["version"] = BUCKETDEM_VERSION;
  json["threads"] = omp_get_max_threads();
  json["dt_s"] = model_.dt_s;
  json["steps"] = state_.step;
  json["particles"] = static_cast<int>(state_.particles.size());
  json["dig_time_s"] = dig_s;
  json["wall_time_s"] = wall_s;
  json["dig_wall_time_s"] = dp_.wall_s;
  json["particle_steps_per_s"] = dp_.wall_s > 0 ? dp_.particle_steps / dp_.wall_s : 0.0;
  json["wall_s_per_simulated_s"] = dig_s > 0 ? dp_.wall_s / dig_s : 0.0;
  json["engine"] = engine_.figures(state_).json();
  json["state_hash"] = scene::hex_key(dem::state_hash(state_));
  json["first_contact_time_s"] = recorder_.first_contact_s();
  json["render_wall_time_s"] = context_.render_wall_s;
  json["half_domain"] = ps.pile.half_domain;
  json["trajectory"] = settings_.trajectory.kind;
  json["start_pose"] = scene::Json{
      {"x_m", dp_.start.x_m}, {"z_m", dp_.start.z_m}, {"pitch_deg", dp_.start.pitch_rad * 180.0 / 3.141592653589793}};
  json["operator_switches"] = sw;
  json["pile"] = pile_json(pile, ps);
  json["measured_metadata"] = scene::Json{{"pile_height_m", ps.pile.height_m},
                                          {"initial_elevation_m", dp_.start.z_m},
                                          {"slope_angle_deg", pile.figures.slope.angle_deg},
                                          {"bulk_unit_weight_kN_m3", pile.figures.bulk_unit_weight_kN_m3}};
  scene::write_file_atomically(request.out / "run.json", scene::json_text(json) + "\n");
}

// the renderer closed, the dig's figures, the final forces.csv and run.json; the checkpoint removed
RunResult DigRun::finish() {
  if (renderer_) {
    renderer_->finish();
    context_.render_wall_s += renderer_->wall_seconds();
  }
  dp_.wall_s = wall_before_ + std::chrono::duration<double>(Clock::now() - dig_clock_).count();
  context_.progress.finish();
  const std::filesystem::path& out = context_.request.out;
  RunResult result;
  result.out_dir = out;
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - context_.t_start).count();
  result.particle_steps_per_s = dp_.wall_s > 0 ? dp_.particle_steps / dp_.wall_s : 0.0;
  result.particles = static_cast<int>(state_.particles.size());
  result.dig_simulated_s = state_.time_s - dp_.dig_start_s;
  result.dig_wall_s = dp_.wall_s;
  result.dig_particle_steps = dp_.particle_steps;
  result.dt_s = model_.dt_s;
  result.engine = engine_.figures(state_);
  result.state_hash = dem::state_hash(state_);
  save_outputs(true, result.wall_time_s);
  std::filesystem::remove(checkpoint_);
  context_.progress.note("run: done, " + (out / "forces.csv").string() + " (" +
                         std::to_string(recorder_.rows().size()) + " rows), " + (out / "run.json").string());
  return result;
}

}  // namespace

RunResult run_scene(const RunOptions& options) {
  const Clock::time_point t_start = Clock::now();
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const RunRequest request = resolve_request(options);
  const LoadedScene loaded = load_scene(options, request);
  const std::filesystem::path& out = request.out;
  // a damaged checkpoint is refused before the pile is made or read
  if (options.resume && std::filesystem::exists(out / "checkpoint.bin")) {
    std::string extra;
    (void)load_dig_checkpoint(out / "checkpoint.bin", loaded.scene_hash, &extra);
    DigProgress progress;
    std::vector<scene::LoadCellRow> rows;
    std::vector<scene::PhaseSwitch> switches;
    read_dig_bytes(extra, out / "checkpoint.bin", progress, rows, switches);
  }
  scene::create_output_folder(out);
  check_output_space(out, options.pile_only ? 0.0 : estimated_output_bytes(loaded.settings));
  if (!options.resume) write_run_request(out, request.scene_file, request.overrides);
  ProgressLine progress(options.progress);

  double render_wall_s = 0.0;
  const Pile pile = make_pile(options, loaded.settings, out, progress, render_wall_s);
  scene::write_file_atomically(out / "pile.json", scene::json_text(pile_json(pile, loaded.settings.pile)) + "\n");
  if (options.pile_only) {
    progress.note("run: pile only, " + (out / "pile.json").string());
    RunResult pile_result;
    pile_result.out_dir = out;
    pile_result.wall_time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    return pile_result;
  }

  const std::filesystem::path checkpoint = out / "checkpoint.bin";
  const double force_scale = loaded.settings.pile.pile.half_domain ? 2.0 : 1.0;
  DigStart start = options.resume && std::filesystem::exists(checkpoint)
                       ? resumed_dig(checkpoint, loaded, progress)
                       : fresh_dig(pile, loaded.settings, loaded.csv, force_scale);
  RunContext context{request, loaded, pile, progress, t_start, render_wall_s};
  DigRun dig(context, std::move(start));
  return dig.run();
}

bool run_complete_for(const RunOptions& options) {
  const std::filesystem::path& dir = options.out_dir;
  if (!std::filesystem::exists(dir / kRunRequestFile) || !std::filesystem::exists(dir / "forces.csv")) return false;
  scene::Json run;
  try {
    run = scene::read_json_file(dir / "run.json");
  } catch (const scene::InputError&) {
    return false;  // missing or cut short: not a finished run
  }
  if (!run.is_object() || run.value("complete", scene::Json()) != true) return false;  // written last
  std::filesystem::path scene_file;
  const std::vector<std::string> overrides = read_run_request(dir, scene_file);
  if (scene_file != std::filesystem::absolute(options.scene) || overrides != options.overrides) return false;
  // the same request is not the same run if the scene file was edited since, or the engine
  // changed what it makes of it (the pile's key holds the pile recipe, bumped with the engine)
  const scene::Config cfg = scene::Config::load(scene_file, overrides);
  const scene::Json pile = run.value("pile", scene::Json());
  return run.value("scene_hash", scene::Json()) == scene::hex_key(scene_hash(cfg)) && pile.is_object() &&
         pile.value("key", scene::Json()) == scene::hex_key(read_run_settings(cfg).pile.key);
}

bool resumed_run_is_complete(const RunOptions& options) {
  RunOptions recorded = options;
  recorded.overrides = read_run_request(options.out_dir, recorded.scene);
  return run_complete_for(recorded);
}

std::uint64_t scene_hash(const scene::Config& cfg) { return dem::text_hash(cfg.canonical_text()); }

}  // namespace app
