// An analytic surrogate of `bucketdem run` for the diagnosis tests: the test
// oracle for physical effects, standing in for DEM runs so the tests take
// seconds. It is NOT the physics; it only gives each catalogue parameter a
// distinct, plausible signature on the dig of synthetic_dig.h:
//   interface_friction  horizontal force x (0.5 + 0.5 tan(phi)/tan(35 deg)), payload untouched
//   particle_size       the upward (negative) vertical force during penetration x s^1.5
//                       (the paper: 3x too large particles, too negative a force)
//   density             every force x rho/2400, the pile's bulk unit weight too
//   bin_width           horizontal force x (1 + 0.5 (w - 0.6)/0.6 u^2), u the progress of the push
//                       (wall friction grows as the bucket goes deeper), payload x (1 + 0.2 (w - 0.6)/0.6)
//   rolling_resistance  horizontal x (1 + 0.8 mu_r), payload x (1 + 0.3 mu_r)
// DEM chaos: a seeded, smooth (AR(1), ~0.15 s) perturbation of a few N during
// contact, independent of the parameters (so one seed is one "pile").
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/record.h"
#include "analysis/seeded_random.h"
#include "analysis/simulation_run.h"
#include "synthetic_dig.h"

namespace analysis::testing {

struct SurrogateParameters {
  double size_scale = 1.0;
  double friction_deg = 35.0;
  double density_kg_m3 = 2400.0;
  double bin_width_m = 0.6;
  double rolling_resistance = 0.0;
};

inline SurrogateParameters parameters_from_overrides(const std::vector<std::string>& overrides) {
  SurrogateParameters p;
  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('=');
    const std::string key = o.substr(0, eq);
    if (key == "bucket.mesh") throw std::invalid_argument("the surrogate has no bucket geometry");
    const double v = std::stod(o.substr(eq + 1));
    if (key == "soil.size_scale") p.size_scale = v;
    else if (key == "contact.particle_bucket.friction_deg") p.friction_deg = v;
    else if (key == "soil.density_kg_m3") p.density_kg_m3 = v;
    else if (key == "bin.width_m") p.bin_width_m = v;
    else if (key == "contact.particle_particle.rolling_resistance") p.rolling_resistance = v;
    else if (key == "bucket.mesh") throw std::invalid_argument("the surrogate has no bucket geometry");
    else throw std::invalid_argument("surrogate: unknown key " + key);
  }
  return p;
}

// a run's record: time 0 at first contact, 2 s of approach before it
inline Record surrogate_run(const SurrogateParameters& p, std::uint64_t seed) {
  SyntheticDig dig;
  Record r = dig.make();
  SeededRandom random(seed * 7919 + 17);
  const double tan35 = std::tan(35.0 * std::numbers::pi / 180.0);
  const double friction = 0.5 + 0.5 * std::tan(p.friction_deg * std::numbers::pi / 180.0) / tan35;
  const double density = p.density_kg_m3 / 2400.0;
  const double width = (p.bin_width_m - 0.6) / 0.6;
  double chaos_h = 0.0, chaos_v = 0.0;
  const double a = std::exp(-0.01 / 0.15);  // AR(1) of a 0.15 s correlation time
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double t = r.time_s[i];
    chaos_h = a * chaos_h + std::sqrt(1 - a * a) * random.normal();
    chaos_v = a * chaos_v + std::sqrt(1 - a * a) * random.normal();
    const bool contact = t >= dig.contact_s && t < dig.separation_s();
    const double u = std::clamp((t - dig.contact_s) / dig.penetration_s, 0.0, 1.0);
    double h = dig.horizontal_N(t) * friction * (1.0 + 0.5 * width * u * u) * (1.0 + 0.8 * p.rolling_resistance);
    double v = dig.vertical_N(t);
    if (t >= dig.contact_s && t < dig.lift_start_s()) v *= std::pow(p.size_scale, 1.5);
    if (t >= dig.lift_start_s()) v *= (1.0 + 0.3 * p.rolling_resistance) * (1.0 + 0.2 * width);
    h *= density;
    v *= density;
    if (contact) h += 4.0 * chaos_h, v += 2.5 * chaos_v;
    r.force(Component::horizontal)[i] = h;
    r.force(Component::vertical)[i] = v;
  }
  for (double& t : r.time_s) t -= dig.contact_s;
  return r;
}

inline double surrogate_unit_weight_kN_m3(const SurrogateParameters& p, std::uint64_t seed) {
  SeededRandom random(seed * 31 + 5);
  return 14.0 * p.density_kg_m3 / 2400.0 * (1.0 + 0.005 * random.normal());  // piles differ by ~0.5 %
}

inline SimulationRun surrogate_simulation_run(const SurrogateParameters& p, std::uint64_t seed,
                                             const std::vector<std::string>& overrides = {}) {
  SimulationRun run;
  run.record = surrogate_run(p, seed);
  run.metadata.seed = static_cast<std::int64_t>(seed);
  run.metadata.overrides = overrides;
  run.metadata.pile.height_m = 0.23;
  run.metadata.pile.slope_deg = 31.0;
  run.metadata.pile.bulk_unit_weight_kN_m3 = surrogate_unit_weight_kN_m3(p, seed);
  run.metadata.initial_elevation_m = 0.04;
  return run;
}

// writes a run directory as `bucketdem run` does (docs/run-output.md)
inline void write_run_dir(const std::filesystem::path& dir, const SimulationRun& run) {
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "forces.csv");
  csv << "time_s,fx_N,fz_N,fy_N,x_m,z_m,pitch_deg,absolute_time_s,payload_kg,contacts,kinetic_energy_J,phase\n";
  csv << std::setprecision(std::numeric_limits<double>::max_digits10);
  const Record& r = run.record;
  for (std::size_t i = 0; i < r.size(); ++i)
    csv << r.time_s[i] << ',' << r.force(Component::horizontal)[i] << ',' << r.force(Component::vertical)[i] << ",0,"
        << r.x_m[i] << ',' << r.z_m[i] << ',' << r.pitch_deg[i] << ',' << r.time_s[i] + 2.0 << ",0.5,12,0.01,"
        << (r.time_s[i] < 6.0 ? "push" : "rotate_lift") << "\n";
  std::ofstream json(dir / "run.json");
  json << std::setprecision(12) << "{\n  \"scene\": \"scenes/small-dig.yaml\", \"scene_hash\": \"abc123\",\n  \"overrides\": [";
  for (std::size_t k = 0; k < run.metadata.overrides.size(); ++k)
    json << (k ? ", " : "") << '"' << run.metadata.overrides[k] << '"';
  json << "],\n  \"seed\": " << run.metadata.seed.value_or(1) << ", \"version\": \"0.1.0\", \"threads\": 2,\n"
       << "  \"first_contact_time_s\": 2.0,\n  \"pile\": {\"height_m\": " << run.metadata.pile.height_m.value_or(0.23)
       << ", \"particles\": 1900, \"slope_deg\": " << run.metadata.pile.slope_deg.value_or(31.0)
       << ", \"bulk_unit_weight_kN_m3\": " << run.metadata.pile.bulk_unit_weight_kN_m3.value_or(14.0)
       << ", \"generated\": false},\n  \"measured_metadata\": {\"pile_height_m\": 0.23, \"initial_elevation_m\": 0.04}\n}\n";
}

}  // namespace analysis::testing
