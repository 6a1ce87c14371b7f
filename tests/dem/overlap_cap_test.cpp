// The closed forms of A ∩ B (overlap_region.cpp) and the cut of A by B's planes against the
// polygon clipping they replace, on random touching pairs of the prototypes: the cap of a
// vertex, edge or face pressed through a face, the tetrahedron of two edges pressed across
// each other, and A cut by B's planes (convex_cut.h) for the rest.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dem/common_plane.h"
#include "dem/overlap_region.h"
#include "dem/support.h"
#include "random_pairs.h"
#include "test_shapes.h"

namespace dem {
namespace {

using test::Body;

// whether each way found a volume
struct Found {
  bool fast = false, clipped = false;
  bool both() const { return fast && clipped; }
};

// A ∩ B along n (A to B) by the closed forms (or the cut) and by the clipping alone
Found overlap_both_ways(const Body& a, const Body& b, const Vec3& n, double tol_m, OverlapIntegrals& fast,
                        OverlapIntegrals& clipped) {
  double top_a = 0.0, bottom_b = 0.0;
  support_vertex(a.world, n, top_a);
  support_vertex(b.world, -n, bottom_b);
  bottom_b = -bottom_b;
  const WorldFaces fa(a.placed()), fb(b.placed());
  Found found;
  found.fast = overlap_integrals(a.placed(), fa, b.placed(), fb, n, top_a, bottom_b, tol_m, true, fast);
  found.clipped = overlap_integrals(a.placed(), fa, b.placed(), fb, n, top_a, bottom_b, tol_m, false, clipped);
  return found;
}

// The worst differences of the fast integrals from the clipping's. The clipping
// counts points within tol outside a plane as inside: a volume change of about tol
// times the overlap's surface, relative ~tol / depth; the points move by that much of
// the cap's width, more where a side face meets the cut at a grazing angle (the
// tolerance then widens the base more).
struct Discrepancy {
  double volume = 0.0, area = 0.0, point = 0.0, area_centre = 0.0;  // in tol / depth (points: x width)
  void add(const OverlapIntegrals& fast, const OverlapIntegrals& clipped, double depth_m, double tol_m) {
    const double scale = tol_m / depth_m, width = std::sqrt(clipped.contact_area_m2);
    volume = std::max(volume, std::abs(fast.volume_m3 - clipped.volume_m3) / clipped.volume_m3 / scale);
    area = std::max(area, std::abs(fast.contact_area_m2 - clipped.contact_area_m2) / clipped.contact_area_m2 / scale);
    point = std::max(point, (fast.centroid_m - clipped.centroid_m).norm() / width / scale);
    area_centre = std::max(area_centre, (fast.area_centre_m - clipped.area_centre_m).norm() / width / scale);
  }
  void expect_below(double volume_and_area, double points) const {
    std::printf("worst: volume %.2g tol/depth, area %.2g tol/depth, point %.2g, area centre %.2g width tol/depth\n",
                volume, area, point, area_centre);
    EXPECT_LT(volume, volume_and_area);
    EXPECT_LT(area, volume_and_area);
    EXPECT_LT(point, points);
    EXPECT_LT(area_centre, points);
  }
};

TEST(OverlapCap, AgreesWithClippingOnRandomPairs) {
  const std::vector<ParticleShape> protos = test::six_prototypes();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int touching = 0, capped = 0, wedged = 0, cut = 0;
  Discrepancy worst;
  for (int trial = 0; trial < 3000; ++trial) {
    Body a, b;
    test::random_touching_pair(protos, rng, a, b);
    PlaneCache cache;
    const ContactGeometry g = find_common_plane(a.placed(), b.placed(), cache, 0.0);
    if (!g.touching) continue;
    ++touching;
    const double tol = 1e-9 * std::min(a.scale, b.scale);
    OverlapIntegrals fast, clipped;
    const Found found = overlap_both_ways(a, b, g.normal, tol, fast, clipped);
    ASSERT_EQ(found.fast, found.clipped) << "trial " << trial;
    if (!found.fast) continue;
    ASSERT_EQ(clipped.method, OverlapMethod::clipping);
    if (fast.method == OverlapMethod::clipping) {
      // the clipping ran in both
      EXPECT_EQ(fast.volume_m3, clipped.volume_m3);
      continue;
    }
    ++(fast.method == OverlapMethod::cap ? capped : fast.method == OverlapMethod::wedges ? wedged : cut);
    worst.add(fast, clipped, -g.gap_m, tol);
  }
  std::printf("%d touching pairs, %d by the direct cap, %d by two wedges, %d by the cut\n", touching, capped, wedged,
              cut);
  EXPECT_GT(touching, 2000);
  EXPECT_GT(capped, 400);  // vertex-face and edge-face contacts are common
  EXPECT_GT(wedged, 100);  // and edge-edge ones
  EXPECT_GT(cut, 100);     // the rest, some of them
  worst.expect_below(10.0, 100.0);
}

// The bucket's plates are thin against the grains (a few mm against 20-40 mm): a grain
// on a plate's edge, or through it, meets several of its faces. Random grains, in random
// poses, pushed into a thin plate from random directions, by up to the plate's thickness.
TEST(OverlapCap, GrainsOnThinPlatesAgreeWithClipping) {
  const std::vector<ParticleShape> protos = test::six_prototypes();
  const ConvexPolyhedron plate = test::box(Vec3(0.03, 0.02, 0.002));
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int touching = 0, fast_ways = 0;
  Discrepancy worst;
  for (int trial = 0; trial < 3000; ++trial) {
    Body a{&protos[rng() % protos.size()].shape, {Vec3::Zero(), test::random_rotation(rng)}, 0.01 + 0.02 * u(rng), {}};
    Body b{&plate, {Vec3(0.02 * (2 * u(rng) - 1), 0.015 * (2 * u(rng) - 1), 0.0), test::random_rotation(rng)}, 1.0, {}};
    a.place();
    b.place();
    // A from a random direction to first contact with B, then in by up to 4 mm
    const Vec3 dir = test::random_rotation(rng) * Vec3::UnitZ();
    const double contact_m = test::move_to_first_contact(b, a, dir, 0.2);
    a.pose.position_m = b.pose.position_m + (contact_m - 0.004 * u(rng)) * dir;
    a.place();
    PlaneCache cache;
    const ContactGeometry g = find_common_plane(a.placed(), b.placed(), cache, 0.0);
    if (!g.touching) continue;
    ++touching;
    const double tol = 1e-9 * std::min(a.scale, 0.002);
    OverlapIntegrals fast, clipped;
    const Found found = overlap_both_ways(a, b, g.normal, tol, fast, clipped);
    ASSERT_EQ(found.fast, found.clipped) << "trial " << trial;
    if (!found.fast || fast.method == OverlapMethod::clipping) continue;
    ++fast_ways;
    worst.add(fast, clipped, -g.gap_m, tol);
  }
  std::printf("%d touching, %d by the closed forms or the cut\n", touching, fast_ways);
  EXPECT_GT(touching, 2000);
  EXPECT_GT(fast_ways, 2000);
  worst.expect_below(10.0, 100.0);
}

// Random poses hardly ever hold an edge parallel to a face, yet grains at rest lie on
// their edges (a quarter of the bench's caps are edge caps): each trial lays a random
// edge of a random prototype nearly flat (tilted by up to 1e-3 rad) on a plate, in a
// random turn about the vertical, and presses it in by 1e-5 to 1e-2 of its size.
TEST(OverlapCap, EdgesLyingOnAPlateAgreeWithClipping) {
  const std::vector<ParticleShape> protos = test::six_prototypes();
  const ConvexPolyhedron plate = test::box(Vec3(0.3, 0.3, 0.01));
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int capped = 0, edge_caps = 0;
  Discrepancy worst;
  for (int trial = 0; trial < 600; ++trial) {
    const ConvexPolyhedron& shape = protos[rng() % protos.size()].shape;
    const ShapeTopology::Edge& e = shape.topology().edges[rng() % shape.topology().edges.size()];
    // the edge's outward direction (its faces' mean normal) turned to -z, its line to x,
    // then tilted a little and turned about z
    const Vec3 out = (shape.face_normals()[static_cast<size_t>(e.face_lo_hi)] +
                      shape.face_normals()[static_cast<size_t>(e.face_hi_lo)]).normalized();
    const Vec3 along = (shape.vertices()[static_cast<size_t>(e.hi)] - shape.vertices()[static_cast<size_t>(e.lo)]).normalized();
    Mat3 body;  // columns: the edge's line, the third axis, the outward direction, in the body frame
    body.col(0) = along;
    body.col(2) = out;
    body.col(1) = out.cross(along);
    Mat3 world;
    world.col(0) = Vec3::UnitX();
    world.col(2) = -Vec3::UnitZ();
    world.col(1) = -Vec3::UnitZ().cross(Vec3::UnitX());
    const Quat lay(world * body.transpose());
    const Quat tilt(Eigen::AngleAxisd(1e-3 * (2 * u(rng) - 1), Vec3::UnitX()) *
                    Eigen::AngleAxisd(1e-3 * (2 * u(rng) - 1), Vec3::UnitY()));
    const Quat turn(Eigen::AngleAxisd(2 * std::acos(-1.0) * u(rng), Vec3::UnitZ()));
    const double scale = 0.01 + 0.01 * u(rng), depth = scale * std::pow(10.0, -5 + 3 * u(rng));
    Body a{&shape, {Vec3::Zero(), (turn * tilt * lay).normalized()}, scale, {}};
    a.place();
    double lowest = INFINITY;
    for (const Vec3& v : a.world) lowest = std::min(lowest, v.z());
    a.pose.position_m = Vec3(0.01, 0.02, -lowest - depth);
    a.place();
    Body b{&plate, {Vec3(0, 0, -0.01), Quat::Identity()}, 1.0, {}};
    b.place();
    int in_plate = 0;
    for (const Vec3& v : a.world) in_plate += v.z() < 0.0;
    edge_caps += in_plate == 2;
    // the clipping's tolerance moves its points by tol x (length / width) on a slender
    // cap, 150 width tol / depth here: the reference clips with 1e-4 of it (no face lies
    // in the plate's plane), so that what is left, measured in tol, is the caps' own error
    const double tol = 1e-9 * scale, reference_tol = 1e-13 * scale;
    OverlapIntegrals fast, clipped, unused;
    ASSERT_TRUE(overlap_both_ways(a, b, -Vec3::UnitZ(), tol, fast, unused).both()) << "trial " << trial;
    ASSERT_TRUE(overlap_both_ways(a, b, -Vec3::UnitZ(), reference_tol, unused, clipped).both()) << "trial " << trial;
    if (fast.method != OverlapMethod::cap) continue;
    ++capped;
    worst.add(fast, clipped, depth, tol);
  }
  std::printf("%d caps, %d of them with two vertices in the plate\n", capped, edge_caps);
  EXPECT_GT(edge_caps, 200);
  EXPECT_GT(capped, 400);
  // the reference's own error is 1e-4 of the clipping's: 0.015 width tol / depth
  worst.expect_below(0.1, 0.1);
}

// A cube standing on a corner, its diagonal along z, pressed h into a plate (top
// at z = 0): A ∩ B is the corner tetrahedron, volume (sqrt(3) h)^3 / 6, centroid
// at z = -h / 4 above the corner, contact area the equilateral cut triangle of
// side sqrt(6) h, centred over the corner.
TEST(OverlapCap, CornerOfACubeInAPlateMatchesTheClosedForm) {
  const ConvexPolyhedron cube = test::box(Vec3(1, 1, 1));
  const ConvexPolyhedron plate = test::box(Vec3(0.3, 0.3, 0.01));
  const double half = 0.006;
  const Quat corner_down = Quat::FromTwoVectors(Vec3(-1, -1, -1).normalized(), -Vec3::UnitZ());
  for (double h : {1e-7, 1e-5, 3e-4}) {
    const double centre_z = std::sqrt(3.0) * half - h;
    Body a{&cube, {Vec3(0.01, 0.02, centre_z), corner_down}, half, {}};
    Body b{&plate, {Vec3(0, 0, -0.01), Quat::Identity()}, 1.0, {}};
    a.place();
    b.place();
    const Vec3 n = -Vec3::UnitZ();  // from the cube (A) into the plate (B)
    const double tol = 1e-9 * half;
    OverlapIntegrals fast, clipped;
    ASSERT_TRUE(overlap_both_ways(a, b, n, tol, fast, clipped).both()) << h;
    const double volume = std::pow(std::sqrt(3.0) * h, 3) / 6.0;
    const double area = std::sqrt(3.0) / 4.0 * 6.0 * h * h;
    const Vec3 corner(0.01, 0.02, -h);
    const Vec3 centroid = corner + Vec3(0, 0, 0.75 * h);
    // exact but for round-off: the corner's depth itself is h only to ~1e-18 m of
    // a 1e-2 m coordinate, 1e-11 of the smallest h
    EXPECT_NEAR(fast.volume_m3, volume, 1e-9 * volume) << h;
    EXPECT_NEAR(fast.contact_area_m2, area, 1e-9 * area) << h;
    EXPECT_LT((fast.centroid_m - centroid).norm(), 1e-9 * h) << h;
    EXPECT_LT((fast.area_centre_m.head<2>() - corner.head<2>()).norm(), 1e-9 * h) << h;
    // the clipping is off by its tolerance: relative tol / h
    EXPECT_NEAR(clipped.volume_m3, volume, 10 * tol / h * volume) << h;
    EXPECT_NE(fast.volume_m3, clipped.volume_m3);  // the closed form did run
  }
}

// A cube turned 45 deg about x, its lowest edge (along x, length 2 half) pressed h into a
// plate (top at z = 0): A ∩ B is the prism of the triangle (y, z) = (0, -h), (+-h, 0),
// volume 2 half h^2, centroid h / 3 under the top; the contact area the two slanted
// faces' shadow, 2 h by 2 half, centred over the edge.
TEST(OverlapCap, EdgeOfACubeInAPlateMatchesTheClosedForm) {
  const ConvexPolyhedron cube = test::box(Vec3(1, 1, 1));
  const ConvexPolyhedron plate = test::box(Vec3(0.3, 0.3, 0.01));
  const double half = 0.006;
  const Quat edge_down(Eigen::AngleAxisd(std::acos(-1.0) / 4, Vec3::UnitX()));
  for (double h : {1e-7, 1e-5, 3e-4}) {
    Body a{&cube, {Vec3(0.01, 0.02, std::sqrt(2.0) * half - h), edge_down}, half, {}};
    Body b{&plate, {Vec3(0, 0, -0.01), Quat::Identity()}, 1.0, {}};
    a.place();
    b.place();
    const double tol = 1e-9 * half;
    OverlapIntegrals fast, clipped;
    ASSERT_TRUE(overlap_both_ways(a, b, -Vec3::UnitZ(), tol, fast, clipped).both()) << h;
    EXPECT_EQ(fast.method, OverlapMethod::cap) << h;
    const double volume = 2.0 * half * h * h, area = 2.0 * h * 2.0 * half;
    EXPECT_NEAR(fast.volume_m3, volume, 1e-9 * volume) << h;
    EXPECT_NEAR(fast.contact_area_m2, area, 1e-9 * area) << h;
    EXPECT_LT((fast.centroid_m - Vec3(0.01, 0.02, -h / 3.0)).norm(), 1e-9 * h) << h;
    EXPECT_LT((fast.area_centre_m.head<2>() - Vec3(0.01, 0.02, 0).head<2>()).norm(), 1e-9 * h) << h;
    EXPECT_NEAR(clipped.volume_m3, volume, 10 * tol / h * volume) << h;
  }
}

// Two unit cubes' edges crossed at right angles: A's edge along x on top of A
// (faces at 45 deg), B's along y under B, pressed h into each other. Near the
// edges A is z <= -|y| and B is z >= -h + |x|: A ∩ B is the tetrahedron with
// vertices (+-h, 0, 0) and (0, +-h, -h), volume 2 h^3 / 3, centroid (0, 0, -h / 2);
// facing B (+z), A's two faces, projected: the square |x| + |y| <= h, area 2 h^2.
TEST(OverlapCap, TwoEdgesCrossedAtRightAnglesMatchTheClosedForm) {
  const ConvexPolyhedron cube = test::box(Vec3(1, 1, 1));
  const double half = 0.006, s2 = std::sqrt(2.0);
  // A: the cube turned 45 deg about x, its top edge along x at z = 0
  const Quat a_turn(Eigen::AngleAxisd(std::acos(-1.0) / 4, Vec3::UnitX()));
  // B: turned 45 deg about y, its bottom edge along y at z = -h
  const Quat b_turn(Eigen::AngleAxisd(std::acos(-1.0) / 4, Vec3::UnitY()));
  for (double h : {1e-7, 1e-5, 3e-4}) {
    Body a{&cube, {Vec3(0, 0, -s2 * half), a_turn}, half, {}};
    Body b{&cube, {Vec3(0, 0, -h + s2 * half), b_turn}, half, {}};
    a.place();
    b.place();
    const double tol = 1e-9 * half;
    OverlapIntegrals fast, clipped;
    ASSERT_TRUE(overlap_both_ways(a, b, Vec3::UnitZ(), tol, fast, clipped).both()) << h;
    EXPECT_EQ(fast.method, OverlapMethod::wedges) << h;
    const double volume = 2.0 * h * h * h / 3.0, area = 2.0 * h * h;
    EXPECT_NEAR(fast.volume_m3, volume, 1e-9 * volume) << h;
    EXPECT_NEAR(fast.contact_area_m2, area, 1e-9 * area) << h;
    EXPECT_LT((fast.centroid_m - Vec3(0, 0, -0.5 * h)).norm(), 1e-9 * h) << h;
    EXPECT_LT(fast.area_centre_m.head<2>().norm(), 1e-9 * h) << h;
    EXPECT_NEAR(clipped.volume_m3, volume, 10 * tol / h * volume) << h;
  }
}

}  // namespace
}  // namespace dem
