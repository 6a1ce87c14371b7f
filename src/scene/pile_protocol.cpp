#include "scene/pile_protocol.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "dem/particles.h"
#include "scene/config_range.h"
#include "scene/input_error.h"
#include "scene/particle_fill.h"
#include "scene/pile_figures.h"

namespace scene {
namespace {

constexpr double kFirstGuessSolidFraction = 0.58;  // of a settled heap of angular gravel

double largest_radius_m(const dem::Model& model, const dem::GrainSizeDistribution& gsd) {
  double r = 0.0;
  for (const dem::ParticleShape& s : model.shapes) r = std::max(r, s.shape.bounding_radius_m());
  return r * gsd.max_size_m();
}

// the highest point of any grain (m): its bounding sphere's top
double top_of_grains_m(const dem::Model& model, const dem::State& state, double floor_z_m) {
  const dem::Particles& p = state.particles;
  double top_m = floor_z_m;
  for (size_t i = 0; i < p.size(); ++i)
    top_m = std::max(top_m, p.position_m[i].z() +
                                p.size_m[i] * model.shapes[static_cast<size_t>(p.shape[i])].shape.bounding_radius_m());
  return top_m;
}

double solid_volume_m3(const dem::State& state) {
  double v = 0.0;
  for (double d : state.particles.size_m) v += d * d * d;
  return v;
}

}  // namespace

const char* pile_stage_name(PileStage stage) {
  switch (stage) {
    case PileStage::fill: return "fill";
    case PileStage::flow: return "flow";
    case PileStage::trim: return "trim";
    case PileStage::done: return "done";
  }
  return "?";
}

PileProtocol::PileProtocol(const dem::Model& model, const BinBodies& bin, const dem::GrainSizeDistribution& gsd,
                           const PileSettings& settings, std::uint64_t seed, PileProgress progress)
    : model_(model), fill_model_(model), bin_(bin), gsd_(gsd), settings_(settings), seed_(seed), progress_(progress),
      driver_(stages()) {
  fill_model_.global_damping = settings.fill_global_damping;
  driver_.resume(static_cast<std::size_t>(progress_.stage));
}

double PileProtocol::box_surface_m(const dem::State& state) const {
  // median of the column heights across the box: the level of the fill, not its peaks
  const double y0 = settings_.half_domain ? 0.0 : bin_.inner_min_y_m;
  std::vector<double> heights;
  const double column_m = 1.5 * gsd_.max_size_m();
  for (double y = y0; y + column_m <= bin_.inner_max_y_m + 1e-12; y += column_m)
    for (const SurfacePoint& q :
         surface_profile(state, bin_.box_min_x_m, bin_.box_max_x_m, column_m, y, y + column_m, gsd_.max_size_m()))
      heights.push_back(q.z_m);
  if (heights.empty()) return bin_.floor_z_m;
  std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2), heights.end());
  return heights[heights.size() / 2];
}

void PileProtocol::drop_batch(dem::State& state) {
  const double top_m = top_of_grains_m(model_, state, bin_.floor_z_m);
  const double gap_m = 0.001;
  FillRegion region;
  region.min_m = dem::Vec3(bin_.box_min_x_m + gap_m, (settings_.half_domain ? 0.0 : bin_.inner_min_y_m) + gap_m,
                           top_m + gap_m);
  region.max_m = dem::Vec3(bin_.box_max_x_m - gap_m, bin_.inner_max_y_m - gap_m, bin_.wall_top_z_m);
  const double grain_m = 2.0 * largest_radius_m(model_, gsd_);
  if (region.max_m.x() - region.min_m.x() < grain_m || region.max_m.y() - region.min_m.y() < grain_m)
    throw InputError("pile_box.length_m and bin.width_m leave a drop region of " +
                     format_number(region.max_m.x() - region.min_m.x()) + " m x " +
                     format_number(region.max_m.y() - region.min_m.y()) + " m, narrower than the largest grain (" +
                     format_number(grain_m) + " m across)");
  if (region.max_m.z() - region.min_m.z() < grain_m)
    throw InputError("pile: the box is full to its top (z = " + std::to_string(top_m) +
                             " m) after " + std::to_string(progress_.batches) + " drops but the surface is at " +
                             std::to_string(progress_.surface_m) + " m, below fill_margin x H = " +
                             std::to_string(settings_.fill_margin * settings_.height_m) +
                             " m: raise bin.wall_height_m or lower pile.height_m");
  const double area_m2 = (region.max_m.x() - region.min_m.x()) * (region.max_m.y() - region.min_m.y());
  const double target_m = settings_.fill_margin * settings_.height_m;
  const double fraction = progress_.batches > 0 && progress_.surface_m > bin_.floor_z_m
                              ? solid_volume_m3(state) / (area_m2 * (progress_.surface_m - bin_.floor_z_m))
                              : kFirstGuessSolidFraction;
  const double wanted_m3 = fraction * area_m2 * (target_m - progress_.surface_m);
  fill_region(model_, state, region, gsd_, wanted_m3, seed_);
}

void PileProtocol::cut_slope(dem::State& state) {
  const double rise = std::tan(settings_.cut_slope_deg * std::numbers::pi / 180.0);
  const double toe_x_m = bin_.box_min_x_m;  // the gate's inner face, at the floor
  progress_.removed_by_cut = static_cast<std::int32_t>(dem::remove_particles(state, [&](int i) {
    const dem::Vec3& x = state.particles.position_m[static_cast<size_t>(i)];
    return x.z() - bin_.floor_z_m > rise * (x.x() - toe_x_m);
  }));
}

// fill ends before a step, when its last drop has settled high enough; flow and trim after
// one, when their settle check moves progress_.stage on
std::vector<RunStage> PileProtocol::stages() {
  const auto left = [this](PileStage stage) {
    return [this, stage](dem::State&) { return progress_.stage != stage; };
  };
  return {{"fill", &fill_model_, [this](dem::State& s) { return fill_is_done(s); },
           [this](dem::State& s) { drop_once_settled(s); }, [this](dem::State& s) { watch_drop(s); }},
          {"flow", &model_, left(PileStage::flow), {}, [this](dem::State& s) { trim_once_flowed(s); }},
          {"trim", &model_, left(PileStage::trim), {}, [this](dem::State& s) { end_once_trimmed(s); }}};
}

bool PileProtocol::fill_is_done(dem::State& state) {
  PileProgress& g = progress_;
  if (g.stage != PileStage::fill) return true;
  if (g.batch_settling || g.batches == 0) return false;
  g.surface_m = box_surface_m(state);
  // stop half-way into the margin: the last drop aimed at the full margin
  const double stop_m = settings_.height_m * (1.0 + 0.5 * (settings_.fill_margin - 1.0));
  if (g.surface_m < stop_m) return false;
  if (settings_.cut_slope_deg > 0.0) cut_slope(state);
  g.stage = PileStage::flow;
  // a level bed keeps its gate: the flow stage is then the fill's settling before the strike-off
  if (settings_.mode == PileMode::slope) {
    dem::BodyState& gate = state.bodies[static_cast<size_t>(bin_.gate_body)];
    if (settings_.gate_lift_speed_m_s > 0.0) gate.velocity_m_s = dem::Vec3(0.0, 0.0, settings_.gate_lift_speed_m_s);
    else gate.active = false;
  }
  g.watch.start(state.time_s);
  return true;
}

void PileProtocol::drop_once_settled(dem::State& state) {
  PileProgress& g = progress_;
  if (g.batch_settling) return;
  if (g.batches >= settings_.max_fill_batches)
    throw std::runtime_error("pile: " + std::to_string(g.batches) + " drops filled the box to " +
                             std::to_string(g.surface_m) + " m only, below H = " +
                             std::to_string(settings_.height_m) + " m (pile.max_fill_batches)");
  drop_batch(state);
  ++g.batches;
  g.batch_settling = 1;
  g.watch.start(state.time_s);
}

void PileProtocol::watch_drop(const dem::State& state) {
  PileProgress& g = progress_;
  if (g.watch.done(settings_.drop_settle, state)) {
    g.batch_settling = 0;
    if (!g.watch.settled(settings_.drop_settle, state.time_s)) ++g.unsettled_stages;
  }
}

// The gate's lower edge starts on the floor (bin_settings.cpp) and rises with its pose; the
// flow's settling is timed from the moment it goes.
bool PileProtocol::gate_still_rising(dem::State& state) {
  dem::BodyState& gate = state.bodies[static_cast<size_t>(bin_.gate_body)];
  if (settings_.mode != PileMode::slope || !gate.active) return false;
  gate_rising_ = bin_.floor_z_m + gate.pose.position_m.z() < top_of_grains_m(model_, state, bin_.floor_z_m);
  if (gate_rising_) return true;
  gate.active = false;
  gate.velocity_m_s = dem::Vec3::Zero();
  progress_.watch.start(state.time_s);
  return true;
}

void PileProtocol::trim_once_flowed(dem::State& state) {
  if (gate_still_rising(state)) return;
  PileProgress& g = progress_;
  SettleCriteria flow = settings_.settle;
  flow.min_s = std::max(flow.min_s, settings_.flow_min_s);
  if (!g.watch.done(flow, state)) return;
  if (!g.watch.settled(flow, state.time_s)) ++g.unsettled_stages;
  const double h = settings_.height_m;
  g.removed_by_trim = static_cast<std::int32_t>(
      dem::remove_particles(state, [&](int i) { return state.particles.position_m[static_cast<size_t>(i)].z() > h; }));
  g.stage = PileStage::trim;
  g.watch.start(state.time_s);
}

void PileProtocol::end_once_trimmed(const dem::State& state) {
  PileProgress& g = progress_;
  if (!g.watch.done(settings_.settle, state)) return;
  if (!g.watch.settled(settings_.settle, state.time_s)) ++g.unsettled_stages;
  g.stage = PileStage::done;
}

std::string PileProtocol::describe() const {
  char line[160];
  const PileProgress& g = progress_;
  if (g.stage == PileStage::fill)
    std::snprintf(line, sizeof line, "fill: drop %d, surface %.3f m of %.3f m", g.batches, g.surface_m,
                  settings_.fill_margin * settings_.height_m);
  else if (g.stage == PileStage::trim)
    std::snprintf(line, sizeof line, "trim: %d removed above H = %.3f m, settling", g.removed_by_trim, settings_.height_m);
  else
    std::snprintf(line, sizeof line, "%s",
                  g.stage != PileStage::flow                ? "done"
                  : settings_.mode == PileMode::bed ? "bed: settling before the strike-off"
                  : gate_rising_                    ? "flow: gate rising"
                                                    : "flow: gate removed, settling");
  return line;
}

}  // namespace scene
