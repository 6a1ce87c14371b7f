#include "app/shear_test.h"

#include <cmath>
#include <string>

#include "dem/particles.h"
#include "scene/pile_protocol.h"

namespace app {
namespace {

// the protocol in bed mode: the box filled past the height, settled, struck off, settled
scene::PileSettings specimen_settings(const scene::ShearSettings& s) {
  scene::PileSettings p;
  p.mode = scene::PileMode::bed;
  p.height_m = s.height_m;
  p.fill_margin = 1.15;
  p.flow_min_s = 0.1;
  return p;
}

double weight_above_N(const dem::Model& model, const dem::State& state, double z_m, int& count) {
  double w = 0.0;
  count = 0;
  for (size_t i = 0; i < state.particles.size(); ++i)
    if (state.particles.position_m[i].z() > z_m) {
      w += state.particles.mass_kg[i] * -model.gravity_m_s2.z();
      ++count;
    }
  return w;
}

// steps the lower half at the shear speed, averaging its soil force over each sample
void shear(const dem::Model& model, const scene::ShearBox& box, const scene::ShearSettings& s, dem::State& state,
           ShearResult& r) {
  const auto lower = static_cast<size_t>(box.lower_body);
  const double t0_s = state.time_s, x0_m = state.bodies[lower].pose.position_m.x();
  const double end_s = s.displacement_m / s.speed_m_s;
  const auto steps_per_sample = static_cast<long>(std::max(1.0, std::round(s.sample_interval_s / model.dt_s)));
  double sum_x = 0.0, sum_z = 0.0;
  long n = 0;
  scene::RunDriver driver({{"shear", &model, [&](dem::State& st) { return st.time_s - t0_s >= end_s; },
                            [&](dem::State& st) { st.bodies[lower].velocity_m_s = dem::Vec3(s.speed_m_s, 0.0, 0.0); },
                            [&](dem::State& st) {
                              // the prescribed position, not the integrated one: no drift
                              st.bodies[lower].pose.position_m.x() = x0_m + s.speed_m_s * (st.time_s - t0_s);
                              sum_x += -st.bodies[lower].force_N.x();
                              sum_z += -st.bodies[lower].force_N.z();
                              r.particle_steps += static_cast<double>(st.particles.size());
                              if (++n < steps_per_sample) return;
                              r.samples.push_back({st.time_s - t0_s, st.bodies[lower].pose.position_m.x() - x0_m,
                                                   sum_x / static_cast<double>(n), sum_z / static_cast<double>(n)});
                              sum_x = sum_z = 0.0;
                              n = 0;
                            }}});
  driver.run(state);
}

}  // namespace

ShearResult run_shear_test(dem::Model model, const dem::GrainSizeDistribution& gsd, const scene::ShearSettings& s,
                           std::uint64_t seed, const std::function<void(const std::string&)>& progress) {
  const scene::ShearBox box = build_shear_box(s);
  model.bodies = box.bodies;
  const double margin_m = 0.5;
  model.domain_min_m = dem::Vec3(-s.length_m - margin_m, -s.width_m - margin_m, -margin_m);
  model.domain_max_m = dem::Vec3(s.length_m + margin_m, s.width_m + margin_m, s.wall_height_m + 2.0);
  dem::State state;
  dem::init_bodies(model, state);
  ShearResult r;
  scene::PileProtocol specimen(model, box.fill_box, gsd, specimen_settings(s), seed);
  specimen.driver().add_hook([&](const dem::State& st) {
    r.particle_steps += static_cast<double>(st.particles.size());
    if (progress && st.step % 2000 == 0)
      progress("specimen " + specimen.describe() + ", t = " + std::to_string(st.time_s) + " s");
  });
  specimen.driver().run(state);
  r.preparation_time_s = state.time_s;
  r.grains = static_cast<int>(state.particles.size());
  r.area_m2 = box.area_m2;
  int all = 0;
  r.specimen_unit_weight_N_m3 = weight_above_N(model, state, -1.0, all) / (s.length_m * s.width_m * s.height_m);
  r.weight_above_N = weight_above_N(model, state, box.plane_z_m, r.grains_above_plane);
  r.weight_below_N = r.specimen_unit_weight_N_m3 * s.length_m * s.width_m * s.height_m - r.weight_above_N;
  if (s.kind == scene::ShearKind::plate) r.weight_below_N = 0.0;  // every grain bears on the plate
  if (progress)
    progress("shearing " + std::to_string(r.grains) + " grains, " + std::to_string(r.weight_above_N) +
             " N above the plane");
  shear(model, box, s, state, r);
  return r;
}

double plane_normal_N(const ShearResult& r, const ShearSample& q) { return q.normal_N - r.weight_below_N; }

double mean_ratio(const ShearResult& r, double from_m, double to_m) {
  double shear = 0.0, normal = 0.0;
  for (const ShearSample& q : r.samples)
    if (q.displacement_m >= from_m && q.displacement_m <= to_m) {
      shear += q.shear_N;
      normal += plane_normal_N(r, q);
    }
  return normal > 0.0 ? shear / normal : std::nan("");
}

}  // namespace app
