// Shapes and small models shared by the dem tests (the prototypes' vertex lists
// are repeated here so the tests do not depend on the YAML asset loader).
#pragma once

#include <vector>

#include "dem/model.h"
#include "dem/particle_shape.h"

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

}  // namespace dem::test
