#include "dem/time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

double critical_time_step_s(const Model& model, double min_size_m) {
  double stiffest_N_m = 0.0;
  for (const ContactParameters& p : model.pair_parameters)
    stiffest_N_m = std::max({stiffest_N_m, p.normal_stiffness_N_m, p.shear_stiffness_N_m});
  double lightest_kg = std::numeric_limits<double>::infinity();
  const double d = min_size_m;
  for (const ParticleShape& s : model.shapes) {
    const double mass = model.particle_density_kg_m3 * d * d * d;
    const double inertia = model.particle_density_kg_m3 * std::pow(d, 5) * s.inertia_per_density_m5.minCoeff();
    const double lever_m = d * s.shape.bounding_radius_m();
    lightest_kg = std::min(lightest_kg, 1.0 / (1.0 / mass + lever_m * lever_m / inertia));
  }
  // two such bodies in series: half the effective mass
  return 2.0 * std::sqrt(0.5 * lightest_kg / stiffest_N_m);
}

}  // namespace dem
