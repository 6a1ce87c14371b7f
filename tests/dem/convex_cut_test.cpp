// ConvexCut (a convex body cut by half-spaces, its topology kept) against closed forms
// and, on random shapes and planes, against an independent construction: every
// intersection of three planes of the body or the cuts that lies inside all of
// them, hulled (ConvexPolyhedron::hull), its volume and centroid by signed tetrahedra.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "dem/convex_cut.h"
#include "random_pairs.h"
#include "test_shapes.h"

namespace dem {
namespace {

using test::Body;

// volume and centroid of what is left, from its faces (cones from the origin): wrong
// windings or an open surface show as a wrong volume
MassProperties cut_mass(const ConvexCut& c) {
  double v6 = 0.0;
  Vec3 m = Vec3::Zero();
  for (int f = 0; f < c.face_slots(); ++f) {
    for (int k = 1; k + 1 < c.face_size(f); ++k) {
      const Vec3 &p = c.face_vertex(f, 0), &q = c.face_vertex(f, k), &r = c.face_vertex(f, k + 1);
      const double t = p.dot(q.cross(r));
      v6 += t;
      m += t * (p + q + r);
    }
  }
  return {v6 / 6.0, m / (4.0 * v6), Mat3::Zero()};
}

TEST(ConvexCut, BoxCutByAxisPlanes) {
  const ConvexPolyhedron cube = test::box(Vec3(1, 1, 1));
  Body b{&cube, {Vec3::Zero(), Quat::Identity()}, 1.0, {}};
  b.place();
  ConvexCut c(b.placed());
  ASSERT_EQ(c.cut(Vec3::UnitZ(), 0.2), ConvexCut::Result::kCut);  // z <= 0.2
  MassProperties m = cut_mass(c);
  EXPECT_NEAR(m.volume_m3, 2 * 2 * 1.2, 1e-12);
  EXPECT_NEAR(m.centroid_m.z(), -0.4, 1e-12);
  ASSERT_EQ(c.cut(Vec3::UnitX(), 0.5), ConvexCut::Result::kCut);  // x <= 0.5
  m = cut_mass(c);
  EXPECT_NEAR(m.volume_m3, 1.5 * 2 * 1.2, 1e-12);
  EXPECT_NEAR(m.centroid_m.x(), -0.25, 1e-12);
  EXPECT_NEAR(m.centroid_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(m.centroid_m.z(), -0.4, 1e-12);
  // a plane beyond the body changes nothing; one in front of it leaves nothing
  ASSERT_EQ(c.cut(Vec3::UnitY(), 3.0), ConvexCut::Result::kCut);
  EXPECT_NEAR(cut_mass(c).volume_m3, 3.6, 1e-12);
  EXPECT_EQ(c.cut(Vec3::UnitY(), -3.0), ConvexCut::Result::kEmpty);
}

// x + y + z <= -2 keeps the corner (-1, -1, -1) of the cube: a right tetrahedron
// with legs 1, volume 1/6, centroid a quarter of the way from the corner
TEST(ConvexCut, CornerOfABox) {
  const ConvexPolyhedron cube = test::box(Vec3(1, 1, 1));
  Body b{&cube, {Vec3(0.3, -0.2, 0.1), Quat::Identity()}, 1.0, {}};
  b.place();
  ConvexCut c(b.placed());
  const Vec3 n = Vec3(1, 1, 1).normalized();
  ASSERT_EQ(c.cut(n, n.dot(Vec3(0.3, -0.2, 0.1)) - 2.0 / std::sqrt(3.0)), ConvexCut::Result::kCut);
  const MassProperties m = cut_mass(c);
  EXPECT_NEAR(m.volume_m3, 1.0 / 6.0, 1e-12);
  EXPECT_LT((m.centroid_m - (Vec3(0.3, -0.2, 0.1) + Vec3(-0.75, -0.75, -0.75))).norm(), 1e-12);
  int faces = 0;
  for (int f = 0; f < c.face_slots(); ++f) faces += c.face_size(f) > 0;
  EXPECT_EQ(faces, 4);
}

// the oracle: the vertices of {x : n_k . x <= o_k for all k} by brute force, hulled
MassProperties half_space_mass(const std::vector<Vec3>& n, const std::vector<double>& o) {
  std::vector<Vec3> corners;
  const int m = static_cast<int>(n.size());
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      for (int k = j + 1; k < m; ++k) {
        Mat3 a;
        a.row(0) = n[i];
        a.row(1) = n[j];
        a.row(2) = n[k];
        if (std::abs(a.determinant()) < 1e-9) continue;
        const Vec3 x = a.partialPivLu().solve(Vec3(o[i], o[j], o[k]));
        bool inside = true;
        for (int q = 0; q < m && inside; ++q) inside = n[q].dot(x) - o[q] <= 1e-12;
        if (inside) corners.push_back(x);
      }
  return ConvexPolyhedron::hull(corners).mass_properties();
}

TEST(ConvexCut, RandomShapesAndPlanesAgreeWithTheHalfSpaceOracle) {
  const std::vector<ParticleShape> protos = test::six_prototypes();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, emptied = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const ConvexPolyhedron& shape = protos[rng() % protos.size()].shape;
    Body b{&shape, {Vec3(u(rng), u(rng), u(rng)), test::random_rotation(rng)}, 0.5 + 0.5 * (u(rng) + 1.0), {}};
    b.place();
    std::vector<Vec3> n;
    std::vector<double> o;
    const PlacedConvex placed = b.placed();
    for (size_t f = 0; f < shape.face_normals().size(); ++f) {
      n.push_back(b.pose.orientation * shape.face_normals()[f]);
      o.push_back(b.scale * shape.face_offsets()[f] + n.back().dot(b.pose.position_m));
    }
    ConvexCut c(placed);
    const int planes = 1 + static_cast<int>(rng() % 4);
    bool empty = false;
    for (int k = 0; k < planes && !empty; ++k) {
      // a plane through a random point near the body's centre
      const Vec3 normal = Vec3(u(rng), u(rng), u(rng)).normalized();
      const double offset = normal.dot(b.pose.position_m + 0.4 * b.scale * Vec3(u(rng), u(rng), u(rng)));
      const ConvexCut::Result r = c.cut(normal, offset);
      ASSERT_TRUE(r == ConvexCut::Result::kCut || r == ConvexCut::Result::kEmpty) << "trial " << trial;
      empty = r == ConvexCut::Result::kEmpty;
      n.push_back(normal);
      o.push_back(offset);
    }
    if (empty) {
      ++emptied;
      continue;
    }
    const MassProperties got = cut_mass(c);
    MassProperties want;
    try {
      want = half_space_mass(n, o);
    } catch (const GeometryError&) {
      continue;  // left flat or empty to round-off: no hull to compare with
    }
    if (want.volume_m3 < 1e-6 * b.scale * b.scale * b.scale) continue;
    ++compared;
    EXPECT_NEAR(got.volume_m3, want.volume_m3, 1e-9 * want.volume_m3) << "trial " << trial;
    EXPECT_LT((got.centroid_m - want.centroid_m).norm(), 1e-9 * b.scale) << "trial " << trial;
  }
  EXPECT_GT(compared, 250);
  EXPECT_GT(emptied, 0);
}

}  // namespace
}  // namespace dem
