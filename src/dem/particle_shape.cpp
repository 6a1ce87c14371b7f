#include "dem/particle_shape.h"

#include "dem/common_plane.h"

namespace dem {

ParticleShape make_particle_shape(std::string name, std::span<const Vec3> points, double weight) {
  const ConvexPolyhedron hull = ConvexPolyhedron::hull(points);
  check_vertex_limit(hull);
  const PrincipalShape principal = to_principal_frame(hull);
  ParticleShape out;
  out.name = std::move(name);
  out.weight = weight;
  out.shape = principal.shape;
  out.inertia_per_density_m5 = principal.inertia_per_density_m5;
  return out;
}

}  // namespace dem
