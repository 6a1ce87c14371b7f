// A particle prototype: a unit-volume convex polyhedron in its principal frame.
// A particle of size d (m) is the prototype scaled by d: volume d^3 (m^3),
// mass rho d^3 (kg), principal moments rho d^5 * inertia_per_density_m5.
#pragma once

#include <span>
#include <string>

#include "dem/convex_polyhedron.h"

namespace dem {

struct ParticleShape {
  std::string name;
  double weight = 1.0;                   // relative number of particles of this shape in a mix
  ConvexPolyhedron shape;                // unit volume, centroid at origin, principal axes
  Vec3 inertia_per_density_m5 = Vec3::Zero();  // principal moments, ascending
};

// Hull of the points, moved to the principal frame and scaled to unit volume.
ParticleShape make_particle_shape(std::string name, std::span<const Vec3> points, double weight = 1.0);

}  // namespace dem
