// find_common_plane against the separating-axis oracle on random pairs.
#include "dem/common_plane.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sat_oracle.h"

namespace dem::test {
namespace {

// Tolerances. The fast path returns the gap evaluated exactly (to round-off)
// along its own normal, so a depth error comes from a normal error theta times
// the lever arm of the supporting features (<= body size, 0.6 m for a plate):
// GJK ends on exact features or at a relative 1e-14 of |v|^2, which bounds
// theta near 1e-7 rad. Round-off on world coordinates of ~1 m is ~1e-16 m.
// 1e-8 m is 1e-6 of a 10 mm particle and ~1e-3 of a realistic DEM overlap.
constexpr double kDepthTolM = 1e-8;
constexpr double kAngleTolRad = 1e-6;

ConvexPolyhedron unit_shape(std::vector<Vec3> pts) { return to_principal_frame(ConvexPolyhedron::hull(pts)).shape; }

const std::vector<ConvexPolyhedron>& prototypes() {
  static const std::vector<ConvexPolyhedron> shapes = [] {
    std::vector<ConvexPolyhedron> s;
    std::vector<Vec3> cube;
    for (int i = 0; i < 8; ++i) cube.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    s.push_back(unit_shape(cube));
    s.push_back(unit_shape({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}));
    s.push_back(unit_shape({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1.6}}));
    s.push_back(unit_shape({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0},
                            {-0.6, -0.6, 1.2}, {0.6, -0.6, 1.2}, {0.6, 0.6, 1.2}, {-0.6, 0.6, 1.2}}));
    s.push_back(unit_shape({{0, 0, 0}, {2.4, 0, 0}, {0.5, 1.6, 0}, {2.9, 1.6, 0},
                            {0.3, 0.2, 1}, {2.7, 0.2, 1}, {0.8, 1.8, 1}, {3.2, 1.8, 1}}));
    s.push_back(unit_shape({{1.2, 0, 0}, {-1.2, 0, 0}, {0, 0.9, 0}, {0, -0.9, 0}, {0, 0, 0.7}, {0, 0, -0.7}}));
    return s;
  }();
  return shapes;
}

// a box centred on the origin, half-extents in m (a bin or bucket plate)
std::shared_ptr<ConvexPolyhedron> slab(const Vec3& half_m) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? half_m.x() : -half_m.x(), i & 2 ? half_m.y() : -half_m.y(),
                     i & 4 ? half_m.z() : -half_m.z());
  return std::make_shared<ConvexPolyhedron>(ConvexPolyhedron::hull(pts));
}

// a body with both representations: the fast path's vertices, the oracle's polyhedron
struct Body {
  std::shared_ptr<const ConvexPolyhedron> shape;
  Pose pose;
  double scale = 1.0;
  std::vector<Vec3> world;
  ConvexPolyhedron world_shape;

  void place() {
    world.clear();
    for (const Vec3& v : shape->vertices()) world.push_back(pose.to_world(scale * v));
    world_shape = shape->transformed(pose.orientation.toRotationMatrix(), pose.position_m, scale);
  }
  PlacedConvex placed() const { return {shape.get(), pose, scale, world}; }
};

Quat random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Quat q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized();
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

struct Pair {
  Body a, b;
  double size_m;  // the smaller particle size
};

// A random pair: B approaches an anchor of A along a random direction up to
// first contact (bisection with the oracle), then is pushed in (half the
// pairs) or pulled out by up to 20 % of the particle size, with small
// separations and overlaps as frequent as large ones (log-uniform half).
Pair random_pair(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto& protos = prototypes();
  auto proto = [&] { return std::make_shared<ConvexPolyhedron>(protos[rng() % protos.size()]); };
  Pair p;
  const double db = 0.01 + 0.01 * u(rng);
  p.b.shape = proto();
  p.b.scale = db;
  p.b.pose.orientation = random_rotation(rng);
  Vec3 anchor_body = Vec3::Zero();
  if (u(rng) < 0.25) {  // a plate: 5 cm bin wall or 6 mm bucket plate
    const Vec3 half(0.05 + 0.25 * u(rng), 0.05 + 0.25 * u(rng), u(rng) < 0.5 ? 0.025 : 0.003);
    p.a.shape = slab(half);
    p.a.scale = 1.0;
    p.size_m = db;
    // anchor inside the plate, often close to its rim so that edges and corners are hit
    for (int k = 0; k < 3; ++k) {
      const double x = (2.0 * u(rng) - 1.0) * half[k];
      anchor_body[k] = (k < 2 && u(rng) < 0.3) ? std::copysign(half[k] * 0.999, x) : x;
    }
  } else {
    const double da = 0.01 + 0.01 * u(rng);
    p.a.shape = proto();
    p.a.scale = da;
    p.size_m = std::min(da, db);
  }
  p.a.pose.orientation = random_rotation(rng);
  p.a.pose.position_m = Vec3(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
  p.a.place();
  const Vec3 anchor = p.a.pose.to_world(anchor_body);
  const Vec3 dir = random_unit(rng);
  p.b.pose.position_m = Vec3::Zero();
  p.b.place();
  double lo = 0.0;
  double hi = p.a.scale * p.a.shape->bounding_radius_m() * 2.0 + db * p.b.shape->bounding_radius_m();
  for (int it = 0; it < 45; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sat_query(p.a.world_shape, p.b.world_shape, anchor + mid * dir).touching ? lo : hi) = mid;
  }
  const double s = 0.2 * p.size_m * (u(rng) < 0.5 ? u(rng) : std::pow(10.0, -5.0 * u(rng)));
  p.b.pose.position_m = anchor + (lo + (u(rng) < 0.5 ? -s : s)) * dir;
  if (u(rng) < 0.5) std::swap(p.a, p.b);  // plates on either side of the pair
  p.a.place();
  p.b.place();
  return p;
}

// Compares a fast result with the oracle. A normal is accepted if it is within
// kAngleTolRad of an oracle axis whose depth is within kDepthTolM of the
// smallest: near-ties between candidate axes have more than one right answer.
struct Check {
  bool ok = true;
  std::string why;
  double depth_err_m = 0.0;
  double angle_err_rad = 0.0;
};

Check compare(const SatResult& o, bool touching, double gap_m, const Vec3& normal) {
  Check c;
  if (touching != o.touching) {
    c.ok = false;
    c.why = touching ? "fast path touching, oracle separated" : "fast path separated, oracle touching";
    return c;
  }
  if (!touching) return c;
  c.depth_err_m = std::abs(-gap_m - o.depth_m);
  c.angle_err_rad = M_PI;
  for (const SatAxis& ax : o.axes) {
    if (ax.depth_m > o.depth_m + kDepthTolM) continue;
    const double ang = std::atan2(ax.normal.cross(normal).norm(), ax.normal.dot(normal));
    c.angle_err_rad = std::min(c.angle_err_rad, ang);
  }
  if (c.depth_err_m > kDepthTolM) {
    c.ok = false;
    c.why = "depth " + std::to_string(-gap_m) + " m vs oracle " + std::to_string(o.depth_m) + " m";
  } else if (c.angle_err_rad > kAngleTolRad) {
    c.ok = false;
    c.why = "normal off every near-optimal axis by " + std::to_string(c.angle_err_rad) + " rad";
  }
  return c;
}

struct Tally {
  int pairs = 0, touching = 0, failures = 0;
  double worst_depth_m = 0.0, worst_angle_rad = 0.0;
  void add(const Check& c, bool t) {
    ++pairs;
    touching += t;
    failures += !c.ok;
    worst_depth_m = std::max(worst_depth_m, c.depth_err_m);
    worst_angle_rad = std::max(worst_angle_rad, c.angle_err_rad);
  }
  std::string str() const {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%d pairs, %d touching, %d disagreements, worst depth error %.3g m, worst normal error %.3g rad",
                  pairs, touching, failures, worst_depth_m, worst_angle_rad);
    return buf;
  }
};

TEST(CommonPlane, CompareDetectsWrongAnswers) {
  std::mt19937_64 rng(7);
  int tested = 0;
  while (tested < 20) {
    Pair p = random_pair(rng);
    const SatResult o = sat_query(p.a.world_shape, p.b.world_shape);
    if (!o.touching || o.depth_m < 1e-4) continue;
    ++tested;
    EXPECT_TRUE(compare(o, true, -o.depth_m, o.normal).ok);
    // a normal tilted by 1e-3 rad, a depth off by 1e-7 m, a flipped flag
    const Vec3 tilted = Eigen::AngleAxisd(1e-3, o.normal.unitOrthogonal()) * o.normal;
    EXPECT_FALSE(compare(o, true, -o.depth_m, tilted).ok);
    EXPECT_FALSE(compare(o, true, -o.depth_m - 1e-7, o.normal).ok);
    EXPECT_FALSE(compare(o, false, 1e-3, o.normal).ok);
  }
}

TEST(CommonPlane, ColdAgreesWithOracleOnRandomPairs) {
  std::mt19937_64 rng(20261212);
  Tally tally;
  int outside_points = 0;
  for (int i = 0; i < 10000; ++i) {
    Pair p = random_pair(rng);
    const SatResult o = sat_query(p.a.world_shape, p.b.world_shape);
    PlaneCache cache;
    const ContactGeometry g = find_common_plane(p.a.placed(), p.b.placed(), cache, 0.0);
    const Check c = compare(o, g.touching, g.gap_m, g.normal);
    tally.add(c, o.touching);
    if (!c.ok) ADD_FAILURE() << "pair " << i << ": " << c.why;
    if (g.touching) {
      // the centre of the overlap region lies in both bodies
      const double tol = 1e-9 + 1e-12;
      const bool in = p.a.world_shape.contains(g.point_m, tol) && p.b.world_shape.contains(g.point_m, tol);
      outside_points += !in;
      // the plane point is half-way between the supporting planes of A and B
      double top_a = -1e9, bottom_b = 1e9;
      for (const Vec3& v : p.a.world) top_a = std::max(top_a, v.dot(g.normal));
      for (const Vec3& v : p.b.world) bottom_b = std::min(bottom_b, v.dot(g.normal));
      EXPECT_NEAR(g.normal.dot(g.plane_point_m), 0.5 * (top_a + bottom_b), 1e-12) << "plane point off the plane";
    }
  }
  EXPECT_EQ(outside_points, 0);
  std::printf("[ cold     ] %s\n", tally.str().c_str());
  EXPECT_GT(tally.touching, 4000);
  EXPECT_LT(tally.touching, 6000);
}

// one DEM step: a small translation and rotation of each body
void nudge(Body& body, std::mt19937_64& rng, double step_m, double turn_rad) {
  body.pose.position_m += step_m * random_unit(rng);
  body.pose.orientation = (Eigen::AngleAxisd(turn_rad, random_unit(rng)) * body.pose.orientation).normalized();
  body.place();
}

TEST(CommonPlane, WarmStartAgreesWithOracleAndColdCall) {
  std::mt19937_64 rng(99);
  Tally warm, chain;
  int warm_cold_mismatch = 0;
  for (int i = 0; i < 2000; ++i) {
    Pair p = random_pair(rng);
    PlaneCache cache;
    find_common_plane(p.a.placed(), p.b.placed(), cache, 0.0);
    // a step of 1e-3 d and 1e-3 rad, as for 1 m/s and 100 rad/s at dt = 10 us
    nudge(p.a, rng, 1e-3 * p.size_m, 1e-3);
    nudge(p.b, rng, 1e-3 * p.size_m, 1e-3);
    const SatResult o = sat_query(p.a.world_shape, p.b.world_shape);
    const ContactGeometry g = find_common_plane(p.a.placed(), p.b.placed(), cache, 0.0);
    const Check c = compare(o, g.touching, g.gap_m, g.normal);
    warm.add(c, o.touching);
    if (!c.ok) ADD_FAILURE() << "warm pair " << i << ": " << c.why;
    PlaneCache cold_cache;
    const ContactGeometry cold = find_common_plane(p.a.placed(), p.b.placed(), cold_cache, 0.0);
    if (cold.touching != g.touching || (g.touching && std::abs(cold.gap_m - g.gap_m) > kDepthTolM)) ++warm_cold_mismatch;
  }
  // longer histories: 50 steps of a pair drifting and spinning through contact
  for (int i = 0; i < 200; ++i) {
    Pair p = random_pair(rng);
    PlaneCache cache;
    const Vec3 drift = random_unit(rng) * 4e-3 * p.size_m;
    for (int step = 0; step < 50; ++step) {
      p.b.pose.position_m += drift;
      nudge(p.b, rng, 1e-3 * p.size_m, 5e-3);
      const SatResult o = sat_query(p.a.world_shape, p.b.world_shape);
      const ContactGeometry g = find_common_plane(p.a.placed(), p.b.placed(), cache, 0.0);
      const Check c = compare(o, g.touching, g.gap_m, g.normal);
      chain.add(c, o.touching);
      if (!c.ok) ADD_FAILURE() << "chain " << i << " step " << step << ": " << c.why;
    }
  }
  EXPECT_EQ(warm_cold_mismatch, 0);
  std::printf("[ warm     ] %s\n[ history  ] %s\n", warm.str().c_str(), chain.str().c_str());
}

TEST(CommonPlane, TiltedCubeOnSlabGetsRestoringPoint) {
  // plate A: top face at z = 0; cube B of 15 mm tilted about y, lowest edge pressed in
  Body plate, cube;
  plate.shape = slab(Vec3(0.2, 0.2, 0.003));
  plate.pose.position_m = Vec3(0.1, -0.2, -0.003);
  plate.place();
  cube.shape = std::make_shared<ConvexPolyhedron>(prototypes()[0]);
  cube.scale = 0.015;
  for (double tilt : {-0.02, -0.005, 0.0, 0.005, 0.02}) {
    cube.pose.orientation = Quat(Eigen::AngleAxisd(tilt, Vec3::UnitY()));
    const Vec3 xy(0.12, -0.21, 0.0);
    // put the lowest corner 0.1 mm below the plate surface
    cube.pose.position_m = xy;
    cube.place();
    double lowest = 1e9;
    for (const Vec3& v : cube.world) lowest = std::min(lowest, v.z());
    cube.pose.position_m.z() = -lowest - 1e-4;
    cube.place();
    PlaneCache cache;
    const ContactGeometry g = find_common_plane(plate.placed(), cube.placed(), cache, 0.0);
    ASSERT_TRUE(g.touching);
    EXPECT_NEAR(g.normal.z(), 1.0, 1e-12);
    EXPECT_TRUE(plate.world_shape.contains(g.point_m, 1e-12) && cube.world_shape.contains(g.point_m, 1e-12));
    // the cube turned by +tilt about y has its +x side lower: the point must sit
    // on that side, so that the normal force (+z) turns it back (torque_y < 0)
    const double offset_x = g.point_m.x() - cube.pose.position_m.x();
    const double torque_y = (g.point_m - cube.pose.position_m).cross(Vec3::UnitZ()).y();
    if (tilt == 0.0) {
      EXPECT_NEAR(offset_x, 0.0, 1e-12);
    } else {
      EXPECT_GT(offset_x * tilt, 0.0) << "tilt " << tilt;
      EXPECT_LT(torque_y * tilt, 0.0) << "tilt " << tilt;
    }
  }
}

// Aligned bodies: parallel faces and edges, coplanar faces, ties between axes
// (particles at rest on a plate, plates of the bin meeting at right angles).
TEST(CommonPlane, AlignedPairsAgreeWithOracle) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Quat turns[] = {Quat::Identity(), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX())),
                        Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ())), Quat(Eigen::AngleAxisd(M_PI, Vec3::UnitY())),
                        Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()))};
  Tally tally;
  for (int i = 0; i < 3000; ++i) {
    Pair p;
    const auto& protos = prototypes();
    p.a.shape = std::make_shared<ConvexPolyhedron>(protos[rng() % protos.size()]);
    p.b.shape = std::make_shared<ConvexPolyhedron>(protos[rng() % protos.size()]);
    if (i % 4 == 0) p.a.shape = slab(Vec3(0.1, 0.1, 0.003));
    p.a.scale = i % 4 == 0 ? 1.0 : 0.015;
    p.b.scale = 0.01 + 0.005 * static_cast<double>(rng() % 3);
    p.a.pose.orientation = turns[rng() % 5];
    p.b.pose.orientation = turns[rng() % 5];
    // centre offsets on a grid of d / 8, nudged by 1e-6 d so that no pair touches exactly
    Vec3 off;
    for (int k = 0; k < 3; ++k)
      off[k] = 0.015 / 8.0 * (static_cast<double>(rng() % 17) - 8.0) + 1.5e-8 * (2.0 * u(rng) - 1.0);
    if (i % 4 == 0) off.z() += 0.003 + 0.5 * p.b.scale * (u(rng) < 0.5 ? 1.0 : 0.9);
    p.a.pose.position_m = Vec3(0.2, -0.1, 0.3);
    p.b.pose.position_m = p.a.pose.position_m + off;
    p.a.place();
    p.b.place();
    const SatResult o = sat_query(p.a.world_shape, p.b.world_shape);
    PlaneCache cache;
    const ContactGeometry g = find_common_plane(p.a.placed(), p.b.placed(), cache, 0.0);
    Check c = compare(o, g.touching, g.gap_m, g.normal);
    // and warm, one step later
    p.b.pose.position_m += Vec3(1e-6, -2e-6, 1e-6);
    p.b.place();
    const SatResult o2 = sat_query(p.a.world_shape, p.b.world_shape);
    const ContactGeometry g2 = find_common_plane(p.a.placed(), p.b.placed(), cache, 0.0);
    const Check c2 = compare(o2, g2.touching, g2.gap_m, g2.normal);
    tally.add(c, o.touching);
    tally.add(c2, o2.touching);
    if (!c.ok) ADD_FAILURE() << "aligned pair " << i << ": " << c.why;
    if (!c2.ok) ADD_FAILURE() << "aligned pair " << i << " (warm): " << c2.why;
    if (g.touching && o.touching) {
      const double tol = 1e-9;
      EXPECT_TRUE(p.a.world_shape.contains(g.point_m, tol) && p.b.world_shape.contains(g.point_m, tol))
          << "aligned pair " << i << ": contact point outside";
    }
  }
  std::printf("[ aligned  ] %s\n", tally.str().c_str());
}

TEST(CommonPlane, SameInputsGiveSameBits) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    Pair p = random_pair(rng);
    PlaneCache c1, c2;
    const ContactGeometry g1 = find_common_plane(p.a.placed(), p.b.placed(), c1, 1e-4);
    const ContactGeometry g2 = find_common_plane(p.a.placed(), p.b.placed(), c2, 1e-4);
    const ContactGeometry w1 = find_common_plane(p.a.placed(), p.b.placed(), c1, 1e-4);
    const ContactGeometry w2 = find_common_plane(p.a.placed(), p.b.placed(), c2, 1e-4);
    for (const auto* pr : {&g1, &w1}) {
      const ContactGeometry& x = *pr;
      const ContactGeometry& y = pr == &g1 ? g2 : w2;
      EXPECT_EQ(x.touching, y.touching);
      EXPECT_EQ(std::memcmp(&x.gap_m, &y.gap_m, sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(x.normal.data(), y.normal.data(), 3 * sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(x.point_m.data(), y.point_m.data(), 3 * sizeof(double)), 0);
    }
  }
}

TEST(CommonPlane, RejectsShapesOver32Vertices) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 40; ++i) {  // points on a sphere (golden spiral): all hull vertices
    const double z = 1.0 - (2.0 * i + 1.0) / 40.0, r = std::sqrt(1.0 - z * z), phi = 2.399963 * i;
    pts.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  Body big, cube;
  big.shape = std::make_shared<ConvexPolyhedron>(ConvexPolyhedron::hull(pts));
  ASSERT_GT(big.shape->vertices().size(), 32u);
  big.scale = 0.01;
  big.place();
  cube.shape = std::make_shared<ConvexPolyhedron>(prototypes()[0]);
  cube.scale = 0.01;
  cube.pose.position_m = Vec3(0.005, 0, 0);
  cube.place();
  PlaneCache cache;
  EXPECT_THROW(find_common_plane(big.placed(), cube.placed(), cache, 0.0), std::length_error);
}

}  // namespace
}  // namespace dem::test
