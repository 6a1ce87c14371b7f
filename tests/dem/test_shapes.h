// Shapes and small models shared by the dem tests (the prototypes' vertex lists
// are repeated here so the tests do not depend on the YAML asset loader).
#pragma once

#include <vector>

#include <cstdint>

#include "dem/model.h"
#include "dem/particle_shape.h"
#include "dem/particles.h"
#include "dem/random.h"
#include "dem/state.h"
#include "dem/time_step.h"

namespace dem::test {

inline std::vector<Vec3> cube_points() {
  return {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
}
inline std::vector<Vec3> tetrahedron_points() { return {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}; }
inline std::vector<Vec3> pyramid_points() { return {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1.6}}; }

inline std::vector<ParticleShape> six_prototypes() {
  std::vector<ParticleShape> s;
  s.push_back(make_particle_shape("cube", cube_points()));
  s.push_back(make_particle_shape("tetrahedron", tetrahedron_points()));
  s.push_back(make_particle_shape("square_pyramid", pyramid_points()));
  s.push_back(make_particle_shape("frustum", std::vector<Vec3>{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0},
                                                                {-0.6, -0.6, 1.2}, {0.6, -0.6, 1.2}, {0.6, 0.6, 1.2}, {-0.6, 0.6, 1.2}}));
  s.push_back(make_particle_shape("parallelepiped", std::vector<Vec3>{{0, 0, 0}, {2.4, 0, 0}, {0.5, 1.6, 0}, {2.9, 1.6, 0},
                                                                       {0.3, 0.2, 1}, {2.7, 0.2, 1}, {0.8, 1.8, 1}, {3.2, 1.8, 1}}));
  s.push_back(make_particle_shape("octahedron", std::vector<Vec3>{{1.2, 0, 0}, {-1.2, 0, 0}, {0, 0.9, 0}, {0, -0.9, 0}, {0, 0, 0.7}, {0, 0, -0.7}}));
  return s;
}

// an axis-aligned box centred at the origin with the given half extents (m)
inline ConvexPolyhedron box(const Vec3& half_m) {
  std::vector<Vec3> p;
  for (Vec3 c : cube_points()) p.push_back(c.cwiseProduct(half_m));
  return ConvexPolyhedron::hull(p);
}

// a model with the six prototypes and one static body: a floor slab whose top face is z = 0
inline Model model_with_floor(double half_width_m = 0.5) {
  Model m;
  m.shapes = six_prototypes();
  KinematicBody floor;
  floor.name = "floor";
  floor.parts.push_back({"floor", box(Vec3(half_width_m, half_width_m, 0.025)).transformed(Mat3::Identity(), Vec3(0, 0, -0.025), 1.0), 1});
  m.bodies.push_back(floor);
  return m;
}

// A small pour on the floor of model_with_floor(0.1): 48 particles of the six
// prototypes (10-14 mm) on a 30 mm lattice, every pair apart, in random
// orientations from seed; dt 0.75 of the critical step of a 10 mm particle. Its
// pairs go from apart to touching and back many times, and it settles.
struct Pour {
  Model model;
  State state;
};
inline Pour lattice_pour(std::uint64_t seed) {
  Pour p{model_with_floor(0.1), State{}};
  p.model.dt_s = 0.75 * critical_time_step_s(p.model, 0.010);
  init_bodies(p.model, p.state);
  const double pitch = 0.03;  // m
  for (int i = 0; i < 48; ++i) {
    const Vec3 x(pitch * (i % 4 - 1.5), pitch * ((i / 4) % 4 - 1.5), 0.02 + pitch * (i / 16));
    const Vec3 axis = Vec3(random_uniform(seed, 1, i) - 0.5, random_uniform(seed, 2, i) - 0.5, 0.3).normalized();
    add_particle(p.model, p.state, i % 6, 0.010 + 0.004 * random_uniform(seed, 3, i),
                 Pose{x, Quat(Eigen::AngleAxisd(6.283 * random_uniform(seed, 4, i), axis))});
  }
  return p;
}

}  // namespace dem::test
