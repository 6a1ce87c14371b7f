#include "app/run_cost.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace app {
namespace {

// the longest the pile protocol may run: every drop to its limit, the flow and the trim
double longest_pile_s(const scene::PileSettings& p) {
  return p.max_fill_batches * p.drop_settle.max_s + p.flow_min_s + 2.0 * p.settle.max_s;
}

// a loose pack of grains of the distribution's middle size (the cube of equal volume)
double box_particles(const scene::PileScene& ps) {
  constexpr double kSolidFraction = 0.6;
  const scene::BinBodies& b = ps.bin;
  const double box_m3 = (b.box_max_x_m - b.box_min_x_m) * (b.inner_max_y_m - b.inner_min_y_m) *
                        ps.pile.height_m * ps.pile.fill_margin;
  const double size_m = std::sqrt(ps.engine.gsd.min_size_m() * ps.engine.gsd.max_size_m());
  return std::max(1.0, kSolidFraction * box_m3 / (size_m * size_m * size_m));
}

}  // namespace

RunCost estimate_run_cost(const RunSettings& s) {
  const double simulated_s = longest_pile_s(s.pile.pile) + s.dig.duration_s + s.dig.hold_s;
  return {simulated_s / s.pile.engine.model.dt_s, box_particles(s.pile)};
}

void check_run_cost(const RunSettings& settings, const scene::Config& cfg, bool allowed) {
  const RunCost cost = estimate_run_cost(settings);
  if (allowed || cost.particle_steps() <= kMaxParticleSteps) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "a time step of %.3g s makes the run cost up to %.3g particle-steps (%.3g steps of about %.3g "
                "particles), beyond the %.0e a run may take unless `run --allow-long-run` is given",
                settings.pile.engine.model.dt_s, cost.particle_steps(), cost.steps, cost.particles, kMaxParticleSteps);
  cfg.fail(cfg.has("time_step_fraction") ? "time_step_fraction" : "time_step_s", text);
}

}  // namespace app
