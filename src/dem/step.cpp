#include "dem/step.h"

#include <chrono>

#include "dem/contact_stage.h"
#include "dem/integrator.h"
#include "dem/neighbour_search.h"

namespace dem {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point& t) {
  const Clock::time_point now = Clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

}  // namespace

void step(const Model& model, State& state) {
  Workspace& w = state.work;
  Clock::time_point t = Clock::now();
  update_world_geometry(model, state);
  update_neighbour_lists(model, state);
  w.neighbour_s += seconds_since(t);
  detect_contacts(model, state);
  w.detection_s += seconds_since(t);
  compute_contact_forces(model, state);
  accumulate_forces(model, state);
  w.force_s += seconds_since(t);
  integrate_particles(model, state);
  advance_bodies(model, state);
  state.time_s += model.dt_s;
  ++state.step;
  if (state.step % 100 == 0) check_health(model, state);
  w.integration_s += seconds_since(t);
}

}  // namespace dem
