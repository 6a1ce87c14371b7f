#include "dem/convex_polyhedron.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dem/common_plane.h"
#include "dem/particle_shape.h"
#include "test_shapes.h"

namespace dem {
namespace {

TEST(ConvexPolyhedron, CubeMassPropertiesMatchClosedForm) {
  const double a = 0.3;  // side (m)
  std::vector<Vec3> p;
  for (const Vec3& c : test::cube_points()) p.push_back(0.5 * a * c + Vec3(1, 2, 3));
  const MassProperties mp = ConvexPolyhedron::hull(p).mass_properties();
  EXPECT_NEAR(mp.volume_m3, a * a * a, 1e-15);
  EXPECT_TRUE(mp.centroid_m.isApprox(Vec3(1, 2, 3), 1e-13));
  // I = m a^2 / 6 about every centroidal axis, no products
  const Mat3 expected = Mat3::Identity() * (a * a * a) * a * a / 6.0;
  EXPECT_TRUE(mp.inertia_per_density_m5.isApprox(expected, 1e-12)) << mp.inertia_per_density_m5;
}

TEST(ConvexPolyhedron, RegularTetrahedronMassPropertiesMatchClosedForm) {
  const ConvexPolyhedron t = ConvexPolyhedron::hull(test::tetrahedron_points());
  const double edge = 2.0 * std::sqrt(2.0);
  const double volume = edge * edge * edge / (6.0 * std::sqrt(2.0));
  const MassProperties mp = t.mass_properties();
  EXPECT_NEAR(mp.volume_m3, volume, 1e-12);
  EXPECT_LT(mp.centroid_m.norm(), 1e-14);
  // I = m e^2 / 20 about any centroidal axis
  EXPECT_TRUE(mp.inertia_per_density_m5.isApprox(Mat3::Identity() * volume * edge * edge / 20.0, 1e-12));
  EXPECT_EQ(t.faces().size(), 4u);
  EXPECT_EQ(t.edges().size(), 6u);
}

TEST(ConvexPolyhedron, SquarePyramidMassPropertiesMatchClosedForm) {
  const double b = 2.0, h = 1.6;
  const MassProperties mp = ConvexPolyhedron::hull(test::pyramid_points()).mass_properties();
  const double m = b * b * h / 3.0;
  EXPECT_NEAR(mp.volume_m3, m, 1e-13);
  EXPECT_NEAR(mp.centroid_m.z(), h / 4.0, 1e-13);
  EXPECT_NEAR(mp.inertia_per_density_m5(2, 2), m * b * b / 10.0, 1e-12);
  EXPECT_NEAR(mp.inertia_per_density_m5(0, 0), m * (b * b / 20.0 + 3.0 * h * h / 80.0), 1e-12);
  EXPECT_NEAR(mp.inertia_per_density_m5(0, 1), 0.0, 1e-13);
}

TEST(ConvexPolyhedron, PrincipalFrameHasUnitVolumeCentredDiagonalInertia) {
  for (const ParticleShape& s : test::six_prototypes()) {
    const MassProperties mp = s.shape.mass_properties();
    EXPECT_NEAR(mp.volume_m3, 1.0, 1e-12) << s.name;
    EXPECT_LT(mp.centroid_m.norm(), 1e-12) << s.name;
    const Mat3& I = mp.inertia_per_density_m5;
    EXPECT_LT((I - Mat3(I.diagonal().asDiagonal())).norm(), 1e-12) << s.name;
    EXPECT_TRUE(I.diagonal().isApprox(s.inertia_per_density_m5, 1e-12)) << s.name;
    EXPECT_LE(I(0, 0), I(1, 1) + 1e-12) << s.name;
    EXPECT_LE(I(1, 1), I(2, 2) + 1e-12) << s.name;
  }
}

TEST(ConvexPolyhedron, PrototypesHaveTheFaceCountsOfFigure7) {
  const auto shapes = test::six_prototypes();
  const size_t faces[] = {6, 4, 5, 6, 6, 8};
  for (size_t i = 0; i < shapes.size(); ++i) EXPECT_EQ(shapes[i].shape.faces().size(), faces[i]) << shapes[i].name;
}

TEST(ConvexPolyhedron, HullDropsInteriorAndDuplicatePoints) {
  auto p = test::cube_points();
  p.push_back(Vec3(0.1, 0.2, 0.3));
  p.push_back(Vec3(1, 1, 1));
  p.push_back(Vec3(1, 0, 1));  // on a face, not a vertex
  const ConvexPolyhedron c = ConvexPolyhedron::hull(p);
  EXPECT_EQ(c.vertices().size(), 8u);
  EXPECT_EQ(c.faces().size(), 6u);
  EXPECT_EQ(c.edges().size(), 12u);
  EXPECT_NEAR(c.bounding_radius_m(), std::sqrt(3.0), 1e-14);
  EXPECT_TRUE(c.contains(Vec3(0.99, 0, 0)));
  EXPECT_FALSE(c.contains(Vec3(1.01, 0, 0)));
}

TEST(ConvexPolyhedron, ValidationRejectsBadFacesWithClearErrors) {
  const std::vector<Vec3> v = test::tetrahedron_points();
  // a valid tetrahedron, faces counter-clockwise seen from outside
  const ConvexPolyhedron t = ConvexPolyhedron::hull(v);
  EXPECT_NO_THROW(ConvexPolyhedron(t.vertices(), t.faces()));
  auto open = t.faces();
  open.pop_back();
  EXPECT_THROW(ConvexPolyhedron(t.vertices(), open), GeometryError);
  auto flipped = t.faces();
  std::reverse(flipped[0].begin(), flipped[0].end());
  try {
    ConvexPolyhedron bad(t.vertices(), flipped);
    FAIL() << "inconsistent winding accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("winding"), std::string::npos) << e.what();
  }
  auto inward = t.faces();
  for (auto& f : inward) std::reverse(f.begin(), f.end());
  EXPECT_THROW(ConvexPolyhedron(t.vertices(), inward), GeometryError);
  // a dented box: one top vertex pushed inwards makes the polyhedron non-convex
  std::vector<Vec3> dented = ConvexPolyhedron::hull(test::cube_points()).vertices();
  const ConvexPolyhedron cube = ConvexPolyhedron::hull(test::cube_points());
  for (Vec3& p : dented)
    if (p == Vec3(1, 1, 1)) p = Vec3(0.5, 0.5, 0.5);
  EXPECT_THROW(ConvexPolyhedron(dented, cube.faces()), GeometryError);
  EXPECT_THROW(ConvexPolyhedron::hull(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}), GeometryError);
}

// A NaN or infinite point made the hull's tolerance NaN and a face empty (a segfault);
// points that span no face, and more points than the brute force can take, are refused too
TEST(ConvexPolyhedron, HullRefusesNonFiniteCoincidentAndTooManyPoints) {
  std::vector<Vec3> nan_tip = test::tetrahedron_points();
  nan_tip.back() = Vec3(0, 0, std::nan(""));
  EXPECT_THROW(ConvexPolyhedron::hull(nan_tip), std::invalid_argument);
  std::vector<Vec3> inf_tip = test::tetrahedron_points();
  inf_tip.back().x() = HUGE_VAL;
  EXPECT_THROW(ConvexPolyhedron::hull(inf_tip), GeometryError);
  EXPECT_THROW(ConvexPolyhedron::hull(std::vector<Vec3>(5, Vec3(1, 2, 3))), GeometryError);
  std::vector<Vec3> many;
  for (std::size_t i = 0; i <= kMaxHullPoints; ++i)
    many.emplace_back(std::cos(0.1 * double(i)), std::sin(0.1 * double(i)), 0.001 * double(i));
  EXPECT_THROW(ConvexPolyhedron::hull(many), GeometryError);
}

// A particle prototype with more hull vertices than the contact kernels take is refused when
// it is made (the prototype library reports it with the file's line), not mid-run
TEST(ParticleShape, APrototypeWithTooManyVerticesIsRefused) {
  std::vector<Vec3> prism;  // a 17-gon prism: 34 hull vertices
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 17; ++k) {
      const double a = 2.0 * 3.141592653589793 * k / 17.0;
      prism.emplace_back(std::cos(a), std::sin(a), 0.5 * z);
    }
  try {
    make_particle_shape("coin", prism, 1.0);
    ADD_FAILURE() << "a 34-vertex prototype was accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("34 vertices"), std::string::npos) << e.what();
  }
  prism.resize(kMaxShapeVertices);  // 17 + 15 vertices: 32, taken
  EXPECT_NO_THROW(make_particle_shape("coin", prism, 1.0));
}

}  // namespace
}  // namespace dem
