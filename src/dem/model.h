// dem::Model: everything that does not change while stepping — shapes,
// materials, kinematic bodies, time step, settings. Built once from a scene.
#pragma once

#include <string>
#include <vector>

#include "dem/contact_law.h"
#include "dem/convex_polyhedron.h"
#include "dem/particle_shape.h"
#include "dem/types.h"

namespace dem {

// one convex part of a kinematic body, in the body's frame (m)
struct KinematicPart {
  std::string name;
  ConvexPolyhedron shape;
  int material = 1;
};

// a rigid assembly of convex parts following a prescribed motion (bin plates, gate, bucket)
struct KinematicBody {
  std::string name;
  std::vector<KinematicPart> parts;
};

// material 0 is the particles'; others belong to body parts
inline constexpr int kParticleMaterial = 0;

struct Model {
  double dt_s = 1.216e-4;
  Vec3 gravity_m_s2 = Vec3(0.0, 0.0, -9.81);
  double particle_density_kg_m3 = 2400.0;
  double global_damping = 0.0;  // alpha_d (Cundall's local damping), dimensionless
  double skin_m = 0.002;        // Verlet skin of the neighbour lists

  std::vector<ParticleShape> shapes;
  std::vector<KinematicBody> bodies;

  // contact parameters per material pair, symmetric, material_count x material_count
  int material_count = 2;
  std::vector<ContactParameters> pair_parameters = std::vector<ContactParameters>(4);

  // blow-up detection: a particle outside this box or faster than this stops the run
  Vec3 domain_min_m = Vec3::Constant(-10.0);
  Vec3 domain_max_m = Vec3::Constant(10.0);
  double max_speed_m_s = 20.0;

  const ContactParameters& parameters(int material_a, int material_b) const {
    return pair_parameters[static_cast<size_t>(material_a * material_count + material_b)];
  }
  void set_parameters(int material_a, int material_b, const ContactParameters& p) {
    pair_parameters[static_cast<size_t>(material_a * material_count + material_b)] = p;
    pair_parameters[static_cast<size_t>(material_b * material_count + material_a)] = p;
  }
  void set_material_count(int n) {
    material_count = n;
    pair_parameters.assign(static_cast<size_t>(n * n), ContactParameters{});
  }
};

}  // namespace dem
