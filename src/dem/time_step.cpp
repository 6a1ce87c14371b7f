#include "dem/time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

double largest_face_area(const ConvexPolyhedron& shape) {
  double largest = 0.0;
  for (const auto& face : shape.faces()) {
    Vec3 twice_area = Vec3::Zero();
    for (size_t i = 1; i + 1 < face.size(); ++i)
      twice_area += (shape.vertices()[face[i]] - shape.vertices()[face[0]])
                        .cross(shape.vertices()[face[i + 1]] - shape.vertices()[face[0]]);
    largest = std::max(largest, 0.5 * twice_area.norm());
  }
  return largest;
}

double critical_time_step_s(const Model& model, double min_size_m) {
  double stiffest_N_m = 0.0;
  for (const ContactParameters& p : model.pair_parameters)
    stiffest_N_m = std::max({stiffest_N_m, p.normal_stiffness_N_m, p.shear_stiffness_N_m});
  double area = 0.0;  // unit-volume shapes: face areas in units of d^2
  for (const ParticleShape& s : model.shapes) area = std::max(area, largest_face_area(s.shape));
  const double mass_kg = model.particle_density_kg_m3 * min_size_m * min_size_m * min_size_m;
  // two such bodies in series: half the mass
  return 2.0 * std::sqrt(0.5 * mass_kg / (stiffest_N_m * std::max(area, 1.0)));
}

double damped_step_factor(double damping_ratio) {
  return std::sqrt(1.0 + damping_ratio * damping_ratio) - damping_ratio;
}

double stable_time_step_s(const Model& model, double min_size_m) {
  double damping_ratio = 0.0;
  for (const ContactParameters& p : model.pair_parameters) damping_ratio = std::max(damping_ratio, p.damping_ratio);
  return critical_time_step_s(model, min_size_m) * damped_step_factor(damping_ratio);
}

}  // namespace dem
