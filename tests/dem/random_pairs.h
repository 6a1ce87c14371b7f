// Random touching pairs of the prototypes, for the tests of the contact kernels
// that need many overlapping configurations (closed-form overlaps, steady faces).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dem/common_plane.h"
#include "dem/particle_shape.h"

namespace dem::test {

// a body placed in the world with its world vertices
struct Body {
  const ConvexPolyhedron* shape;
  Pose pose;
  double scale;
  std::vector<Vec3> world;
  void place() {
    world.clear();
    for (const Vec3& v : shape->vertices()) world.push_back(pose.to_world(scale * v));
  }
  PlacedConvex placed() const { return {shape, pose, scale, world}; }
};

inline Quat random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
}

// Moves `moving` from `fixed`'s position along dir (unit) to where the two first touch:
// a bisection of the cold query over [0, reach_m]. Returns the distance on the touching
// side (the other side is within reach_m / 2^50 of it).
inline double move_to_first_contact(const Body& fixed, Body& moving, const Vec3& dir, double reach_m) {
  double lo = 0.0, hi = reach_m;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    moving.pose.position_m = fixed.pose.position_m + mid * dir;
    moving.place();
    PlaneCache cold;
    (find_common_plane(fixed.placed(), moving.placed(), cold, 0.0).touching ? lo : hi) = mid;
  }
  return lo;
}

// Two random prototypes of 10-20 mm in random poses, B moved along a random
// direction to first contact with A (bisection of the cold query), then pushed
// in by 1e-5 to 1e-2 of the smaller size. Not every such pair ends up touching
// (the query decides): the caller checks.
inline void random_touching_pair(const std::vector<ParticleShape>& protos, std::mt19937_64& rng, Body& a, Body& b) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  a = Body{&protos[rng() % protos.size()].shape, {Vec3(0.1, -0.2, 0.3), random_rotation(rng)}, 0.01 + 0.01 * u(rng), {}};
  b = Body{&protos[rng() % protos.size()].shape, {Vec3::Zero(), random_rotation(rng)}, 0.01 + 0.01 * u(rng), {}};
  a.place();
  const Vec3 dir = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
  const double lo = move_to_first_contact(a, b, dir, 0.1);
  const double size = std::min(a.scale, b.scale);
  b.pose.position_m = a.pose.position_m + (lo - size * std::pow(10.0, -5.0 + 3.0 * u(rng))) * dir;
  b.place();
}

}  // namespace dem::test
