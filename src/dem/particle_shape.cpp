#include "dem/particle_shape.h"

namespace dem {

ParticleShape make_particle_shape(std::string name, std::span<const Vec3> points, double weight) {
  const PrincipalShape principal = to_principal_frame(ConvexPolyhedron::hull(points));
  ParticleShape out;
  out.name = std::move(name);
  out.weight = weight;
  out.shape = principal.shape;
  out.inertia_per_density_m5 = principal.inertia_per_density_m5;
  return out;
}

}  // namespace dem
