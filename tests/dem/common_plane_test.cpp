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

TEST(CommonPlane, CompareDetectsWrongAnswers) {
  std::mt19937_64 rng(7);
  int tested = 0;
  while (tested < 20) {
    Pair p = random_pair(rng);
    const SatResult o = sat_query(p.a.world_shape, p.b.world_shape);
    if (!o.touching || o.depth_m < 1e-4) continue;
    ++tested;
    EXPECT_TRUE(compare(o, true, -o.depth_m, o.normal).ok);
    // a normal tilted by 1e-3 rad, a depth off by 1e-7 m, a wrong flag, a reversed normal
    const Vec3 tilted = Eigen::AngleAxisd(1e-3, o.normal.unitOrthogonal()) * o.normal;
    EXPECT_FALSE(compare(o, true, -o.depth_m, tilted).ok);
    EXPECT_FALSE(compare(o, true, -o.depth_m - 1e-7, o.normal).ok);
    EXPECT_FALSE(compare(o, false, 1e-3, o.normal).ok);
    EXPECT_FALSE(compare(o, true, -o.depth_m, -o.normal).ok);  // A and B swapped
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
      EXPECT_NEAR(g.normal.dot(g.area_centre_m), 0.5 * (top_a + bottom_b), 1e-12) << "area centre off the plane";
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
    // the overlap is a prism along y: its x-z section is the tilted square cut at z = 0
    std::vector<Eigen::Vector2d> sq, cut;
    for (const auto& [x, z] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const Vec3 w = cube.pose.to_world(cube.scale * 0.5 * Vec3(x, 0, z));
      sq.emplace_back(w.x(), w.z());
    }
    for (size_t i = 0; i < sq.size(); ++i) {  // keep z <= 0
      const auto& p0 = sq[i];
      const auto& p1 = sq[(i + 1) % sq.size()];
      if (p0.y() <= 0.0) cut.push_back(p0);
      if ((p0.y() <= 0.0) != (p1.y() <= 0.0)) cut.push_back(p0 + (p0.y() / (p0.y() - p1.y())) * (p1 - p0));
    }
    double area2 = 0.0;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < cut.size(); ++i) {  // shoelace
      const auto& p0 = cut[i];
      const auto& p1 = cut[(i + 1) % cut.size()];
      const double cr = p0.x() * p1.y() - p1.x() * p0.y();
      area2 += cr;
      c += cr * (p0 + p1);
    }
    c /= 3.0 * area2;
    EXPECT_NEAR(g.point_m.x(), c.x(), 1e-9) << "tilt " << tilt;
    EXPECT_NEAR(g.point_m.y(), cube.pose.position_m.y(), 1e-9) << "tilt " << tilt;
    EXPECT_NEAR(g.point_m.z(), c.y(), 1e-9) << "tilt " << tilt;
    // the contact area is the x-range of the cut section, the whole width in y
    double xlo = 1e9, xhi = -1e9;
    for (const auto& q : cut) {
      xlo = std::min(xlo, q.x());
      xhi = std::max(xhi, q.x());
    }
    EXPECT_NEAR(g.area_centre_m.x(), 0.5 * (xlo + xhi), 1e-9) << "tilt " << tilt;
    // volume = section x width, contact area = x-range x width (the Winkler force's inputs);
    // 1e-6: the clipper counts points within 1e-9 of the plate size outside a plane as inside
    EXPECT_NEAR(g.overlap_volume_m3, 0.5 * area2 * cube.scale, 1e-6 * 0.5 * area2 * cube.scale) << "tilt " << tilt;
    EXPECT_NEAR(g.contact_area_m2, (xhi - xlo) * cube.scale, 1e-6 * (xhi - xlo) * cube.scale) << "tilt " << tilt;
    EXPECT_NEAR(g.area_centre_m.y(), cube.pose.position_m.y(), 1e-9) << "tilt " << tilt;
    EXPECT_NEAR(g.area_centre_m.z(), g.plane_point_m.z(), 1e-12) << "tilt " << tilt;
    const double offset_x = g.point_m.x() - cube.pose.position_m.x();
    const double torque_y = (g.point_m - cube.pose.position_m).cross(Vec3::UnitZ()).y();
    if (tilt == 0.0) {
      // the clipper counts points within 1e-9 of the radius outside a plane as inside
      EXPECT_NEAR(offset_x, 0.0, 1e-9);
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
    auto point_inside = [&](const ContactGeometry& r) {
      const double tol = 1e-9;
      return !r.touching || (p.a.world_shape.contains(r.point_m, tol) && p.b.world_shape.contains(r.point_m, tol));
    };
    EXPECT_TRUE(point_inside(g)) << "aligned pair " << i << ": contact point outside";
    // and warm, one step later
    p.b.pose.position_m += Vec3(1e-6, -2e-6, 1e-6);
    p.b.place();
    const SatResult o2 = sat_query(p.a.world_shape, p.b.world_shape);
    const ContactGeometry g2 = find_common_plane(p.a.placed(), p.b.placed(), cache, 0.0);
    const Check c2 = compare(o2, g2.touching, g2.gap_m, g2.normal);
    EXPECT_TRUE(point_inside(g2)) << "aligned pair " << i << " (warm): contact point outside";
    tally.add(c, o.touching);
    tally.add(c2, o2.touching);
    if (!c.ok) ADD_FAILURE() << "aligned pair " << i << ": " << c.why;
    if (!c2.ok) ADD_FAILURE() << "aligned pair " << i << " (warm): " << c2.why;
  }
  std::printf("[ aligned  ] %s\n", tally.str().c_str());
}

// side-by-side cubes, faces coplanar or not: the point is the centre of the overlap box
TEST(CommonPlane, AlignedCubesGetTheCentreOfTheOverlapBox) {
  Body a, b;
  a.shape = b.shape = std::make_shared<ConvexPolyhedron>(prototypes()[0]);
  a.scale = 0.01;
  b.scale = 0.008;
  a.pose.position_m = Vec3(0.1, 0.2, 0.3);
  a.place();
  for (const Vec3& shift : {Vec3(0, 0, 0), Vec3(0, 0.001, 0), Vec3(0, 0.001, -0.002), Vec3(0, 0.003, 0.001)}) {
    b.pose.position_m = a.pose.position_m + Vec3(0.009 - 1e-4, 0, 0) + shift;
    b.place();
    PlaneCache cache;
    const ContactGeometry g = find_common_plane(a.placed(), b.placed(), cache, 0.0);
    ASSERT_TRUE(g.touching);
    Vec3 lo, hi;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::max(a.pose.position_m[k] - 0.005, b.pose.position_m[k] - 0.004);
      hi[k] = std::min(a.pose.position_m[k] + 0.005, b.pose.position_m[k] + 0.004);
    }
    EXPECT_LT((g.point_m - 0.5 * (lo + hi)).norm(), 1e-9) << "shift " << shift.transpose();
    EXPECT_LT((g.area_centre_m - 0.5 * (lo + hi)).norm(), 1e-9) << "shift " << shift.transpose();
    EXPECT_NEAR(g.gap_m, -1e-4, 1e-12);
  }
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
