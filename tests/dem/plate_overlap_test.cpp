// The overlap volume of a particle pressed into a plate, where the plate's side
// faces may or may not cut the particle: overlap_integrals drops the plate faces
// whose plane has the whole particle on its inner side (they cannot bound A ∩ B);
// these cases would catch it dropping one that does.
#include <gtest/gtest.h>

#include <vector>

#include "dem/common_plane.h"
#include "test_shapes.h"

namespace dem {
namespace {

struct Placed {
  ConvexPolyhedron shape;
  Pose pose;
  double scale = 1.0;
  std::vector<Vec3> world;
  Placed(ConvexPolyhedron s, const Vec3& position_m, double scale_m) : shape(std::move(s)), scale(scale_m) {
    pose.position_m = position_m;
    for (const Vec3& v : shape.vertices()) world.push_back(pose.to_world(scale * v));
  }
  PlacedConvex placed() const { return {&shape, pose, scale, world}; }
};

// an axis-aligned cube of side 10 mm (A) pressed 0.1 mm into the top of an
// axis-aligned plate (B, top at z = 0, |x| <= 0.3, |y| <= 0.2) at (x, y): A ∩ B
// is a box, its volume and centroid known in closed form
void expect_box_overlap(double x_m, double y_m) {
  const double half = 0.005, depth = 1e-4;
  const Placed cube(test::box(Vec3(1, 1, 1)), Vec3(x_m, y_m, half - depth), half);
  const Placed plate(test::box(Vec3(0.3, 0.2, 0.003)), Vec3(0, 0, -0.003), 1.0);
  PlaneCache cache;
  const ContactGeometry g = find_common_plane(cube.placed(), plate.placed(), cache, 0.0);
  ASSERT_TRUE(g.touching);
  EXPECT_NEAR(g.gap_m, -depth, 1e-12);
  const double x0 = std::max(x_m - half, -0.3), x1 = std::min(x_m + half, 0.3);
  const double y0 = std::max(y_m - half, -0.2), y1 = std::min(y_m + half, 0.2);
  const double area = (x1 - x0) * (y1 - y0), volume = area * depth;
  // points within 1e-9 of the cube's radius outside a plane count as inside: the
  // depth (0.1 mm) is then long by up to ~1e-11 m, 1e-7 of it, and an overhang
  // (cut by a plate side) wider by as much
  EXPECT_NEAR(g.overlap_volume_m3, volume, 1e-6 * volume) << "at " << x_m << ", " << y_m;
  EXPECT_NEAR(g.contact_area_m2, area, 1e-7 * area) << "at " << x_m << ", " << y_m;
  const Vec3 centroid(0.5 * (x0 + x1), 0.5 * (y0 + y1), -0.5 * depth);
  EXPECT_LT((g.point_m - centroid).norm(), 1e-9) << g.point_m.transpose();
}

TEST(PlateOverlap, ParticleInsideThePlateOutline) {
  expect_box_overlap(0.0, 0.0);
  expect_box_overlap(0.29, -0.19);  // 5 mm short of two edges: the side faces are near but do not cut
}

TEST(PlateOverlap, ParticleOverhangingAnEdgeOrACorner) {
  expect_box_overlap(0.298, 0.0);     // the x+ side face cuts the cube
  expect_box_overlap(-0.1, -0.197);   // the y- side face cuts it
  expect_box_overlap(0.302, 0.196);   // a corner: two side faces cut it
}

}  // namespace
}  // namespace dem
