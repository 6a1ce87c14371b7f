#include "scene/tool_mesh.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "dem/common_plane.h"
#include "scene/input_error.h"
#include "temp_dir.h"

namespace {

using dem::Vec3;
using scene_test::TempDir;

const std::filesystem::path kBucket = std::filesystem::path(BUCKETDEM_SOURCE_DIR) / "assets" / "bucket.obj";
constexpr double kThickness_m = 0.006;
constexpr double kTol_m = 1e-9;

struct Box {
  Vec3 lo, hi;
  Vec3 size() const { return hi - lo; }
};

Box bounds(const dem::ConvexPolyhedron& shape) {
  Box b{shape.vertices()[0], shape.vertices()[0]};
  for (const Vec3& v : shape.vertices()) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

const scene::ToolPart& part_named(const std::vector<scene::ToolPart>& parts, const std::string& name) {
  for (const auto& p : parts)
    if (p.name == name) return p;
  throw std::runtime_error("no part " + name);
}

std::string error_loading(const std::filesystem::path& file) {
  try {
    scene::load_tool_mesh(file);
  } catch (const scene::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ToolMesh, ShippedBucketHasFivePlatesOfTheDocumentedSize) {
  const auto parts = scene::load_tool_mesh(kBucket);
  ASSERT_EQ(parts.size(), 5u);
  const double inner_width_m = 0.31 - 2 * kThickness_m;

  const Box bottom = bounds(part_named(parts, "bottom").shape);
  EXPECT_NEAR(bottom.size().x(), 0.16, kTol_m);  // depth from the cutting edge to the back plate
  EXPECT_NEAR(bottom.size().y(), inner_width_m, kTol_m);
  EXPECT_NEAR(bottom.size().z(), kThickness_m, kTol_m);
  EXPECT_NEAR(bottom.hi.x(), 0.0, kTol_m);  // the cutting edge is the origin
  EXPECT_NEAR(bottom.hi.z(), 0.0, kTol_m);

  const Box back = bounds(part_named(parts, "back").shape);
  EXPECT_NEAR(back.size().x(), kThickness_m, kTol_m);
  EXPECT_NEAR(back.size().z(), 0.14 + 2 * kThickness_m, kTol_m);  // 0.14 m inside, plus floor and roof
  EXPECT_NEAR(back.hi.x(), -0.16, kTol_m);

  const Box top = bounds(part_named(parts, "top").shape);
  EXPECT_NEAR(top.size().x(), 0.07, kTol_m);
  EXPECT_NEAR(top.lo.z(), 0.14, kTol_m);

  for (const char* name : {"side_left", "side_right"}) {
    const auto& side = part_named(parts, name).shape;
    const Box b = bounds(side);
    EXPECT_NEAR(b.size().y(), kThickness_m, kTol_m) << name;
    EXPECT_NEAR(b.size().x(), 0.16 + kThickness_m, kTol_m) << name;
    // the front edge rises 0.10 m above the floor at the cutting edge
    double front_top_m = -1.0;
    for (const Vec3& v : side.vertices())
      if (std::abs(v.x()) < kTol_m) front_top_m = std::max(front_top_m, v.z());
    EXPECT_NEAR(front_top_m, 0.10, kTol_m) << name;
    // a pentagonal prism: its volume is the profile's area (shoelace) times the thickness
    const std::array<std::array<double, 2>, 5> profile{
        {{0.0, -kThickness_m}, {0.0, 0.10}, {-0.09, 0.146}, {-0.166, 0.146}, {-0.166, -kThickness_m}}};
    double twice_area = 0.0;
    for (size_t i = 0; i < profile.size(); ++i) {
      const auto& p = profile[i];
      const auto& q = profile[(i + 1) % profile.size()];
      twice_area += p[0] * q[1] - q[0] * p[1];
    }
    EXPECT_NEAR(side.mass_properties().volume_m3, 0.5 * std::abs(twice_area) * kThickness_m, 1e-12) << name;
  }
  const Box left = bounds(part_named(parts, "side_left").shape);
  const Box right = bounds(part_named(parts, "side_right").shape);
  EXPECT_NEAR(left.hi.y() - right.lo.y(), 0.31, kTol_m);  // overall width
  EXPECT_GT(left.lo.y(), 0.0);                             // +y is the left side
}

TEST(ToolMesh, NonConvexPartIsRejectedByName) {
  TempDir dir;
  // an L-shaped prism: closed and outward, but its inner corner is a dent
  const auto file = dir.write("bent.obj",
                              "o good_box\n"
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                              "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"
                              "o bent_plate\n"
                              "v 0 0 2\nv 2 0 2\nv 2 1 2\nv 1 1 2\nv 1 2 2\nv 0 2 2\n"
                              "v 0 0 3\nv 2 0 3\nv 2 1 3\nv 1 1 3\nv 1 2 3\nv 0 2 3\n"
                              "f 9 14 13 12 11 10\nf 15 16 17 18 19 20\n"
                              "f 9 10 16 15\nf 10 11 17 16\nf 11 12 18 17\nf 12 13 19 18\nf 13 14 20 19\nf 14 9 15 20\n");
  const std::string message = error_loading(file);
  EXPECT_NE(message.find("part 'bent_plate' is not convex"), std::string::npos) << message;
  EXPECT_EQ(message.find("good_box"), std::string::npos) << message;
}

TEST(ToolMesh, OpenOrInwardSurfaceIsRejected) {
  TempDir dir;
  // a unit cube with its top face missing: every vertex is on the hull, the volume is wrong
  const auto open = dir.write("open.obj",
                              "o open_box\n"
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                              "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  EXPECT_NE(error_loading(open).find("part 'open_box' is not a closed surface"), std::string::npos);
  const auto inward = dir.write("inward.obj",
                                "o inside_out\n"
                                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                "f 1 2 3\nf 1 4 2\nf 2 4 3\nf 1 3 4\n");
  EXPECT_NE(error_loading(inward).find("part 'inside_out' has its faces wound inwards"), std::string::npos);
}

TEST(ToolMesh, StlSolidIsOnePart) {
  TempDir dir;
  const auto file = dir.write("tet.stl",
                              "solid tet\n"
                              "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                              "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                              "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
                              "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
                              "endsolid tet\n");
  const auto parts = scene::load_tool_mesh(file);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].shape.vertices().size(), 4u);  // the repeated corners were joined
  EXPECT_NEAR(parts[0].shape.mass_properties().volume_m3, 1.0 / 6.0, 1e-12);
}

// A convex part with more vertices than the contact kernels take (dem::kMaxShapeVertices) is
// refused on loading, with the part named: before, the curved bucket's 44-vertex side plates
// loaded and the run aborted ("find_common_plane: shapes are limited to 32 vertices") at the
// first grain that touched one.
TEST(ToolMesh, APartWithTooManyVerticesIsRefusedOnLoading) {
  TempDir dir;
  constexpr int kSides = 17;  // a 17-gon prism: 34 vertices
  std::ostringstream obj;
  obj << "o round_plate\n";
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * 3.141592653589793 * k / kSides;
      obj << "v " << 0.1 * std::cos(a) << " " << 0.1 * std::sin(a) << " " << 0.006 * z << "\n";
    }
  obj << "f";  // the bottom, counter-clockwise seen from below
  for (int k = kSides; k >= 1; --k) obj << " " << k;
  obj << "\nf";
  for (int k = 1; k <= kSides; ++k) obj << " " << kSides + k;
  obj << "\n";
  for (int k = 0; k < kSides; ++k) {
    const int a = k + 1, b = (k + 1) % kSides + 1;
    obj << "f " << a << " " << b << " " << b + kSides << " " << a + kSides << "\n";
  }
  const std::string message = error_loading(dir.write("round.obj", obj.str()));
  EXPECT_NE(message.find("part 'round_plate' has 34 vertices; contact detection handles at most 32"), std::string::npos)
      << message;
}

// A NaN vertex made the hull's tolerance NaN and crashed it; it is refused by part
TEST(ToolMesh, ANonFiniteVertexIsRefusedNamingThePart) {
  TempDir dir;
  std::string obj = scene_test::read_text(kBucket);
  const std::size_t first = obj.find("\nv ") + 1;
  obj.replace(first, obj.find('\n', first) - first, "v nan nan nan");
  const auto file = dir.write("nan.obj", obj);
  const std::string message = error_loading(file);
  EXPECT_EQ(message.rfind(file.string() + ": part 'bottom'", 0), 0u) << message;
  EXPECT_NE(message.find("not a finite number"), std::string::npos) << message;
}

TEST(ToolMesh, MissingOrUnreadableFile) {
  TempDir dir;
  EXPECT_NE(error_loading(dir.path() / "nothing.obj").find("nothing.obj: cannot open the mesh file"),
            std::string::npos);
  const auto garbage = dir.write("garbage.obj", "this is not a mesh\n");
  EXPECT_FALSE(error_loading(garbage).empty());
}

}  // namespace

// the bucket_geometry alternative (scripts/make_curved_bucket.py): every part convex,
// the same width and cutting edge as the flat bucket, the teeth reaching ahead of it
TEST(ToolMesh, CurvedBucketWithTeethLoadsAsConvexParts) {
  const auto parts = scene::load_tool_mesh(std::filesystem::path(BUCKETDEM_SOURCE_DIR) / "assets" /
                                           "bucket_curved_teeth.obj");
  ASSERT_EQ(parts.size(), 16u);  // floor, six back segments, lip, two sides in two halves each, four teeth
  Box all = bounds(parts.front().shape);
  for (const auto& p : parts) {
    const Box b = bounds(p.shape);
    all.lo = all.lo.cwiseMin(b.lo);
    all.hi = all.hi.cwiseMax(b.hi);
    EXPECT_GT(p.shape.mass_properties().volume_m3, 0.0) << p.name;
    EXPECT_LE(p.shape.vertices().size(), dem::kMaxShapeVertices) << p.name;
  }
  EXPECT_NEAR(all.size().y(), 0.31, kTol_m);
  EXPECT_NEAR(bounds(part_named(parts, "tooth_1").shape).hi.x(), 0.03, kTol_m);
  EXPECT_NEAR(bounds(part_named(parts, "bottom").shape).hi.z(), 0.0, kTol_m);
  EXPECT_NEAR(all.hi.z(), 0.146, kTol_m);  // the top lip, 0.14 m above the floor plus the plate
}

// the bevelled cutting edge (docs/bucket.md): the flat bucket's parts, but the floor ends in
// a sharp edge at the origin; its underside rises at 30 deg, so no floor vertex at the front
// lies below the inner face, and the floor's volume is the flat plate's less the wedge cut off
TEST(ToolMesh, BevelledBucketEndsItsFloorInASharpEdge) {
  const std::filesystem::path assets = std::filesystem::path(BUCKETDEM_SOURCE_DIR) / "assets";
  const auto flat = scene::load_tool_mesh(assets / "bucket.obj");
  const auto bevelled = scene::load_tool_mesh(assets / "bucket_bevelled.obj");
  ASSERT_EQ(bevelled.size(), flat.size());
  const auto& floor = part_named(bevelled, "bottom").shape;
  for (const Vec3& v : floor.vertices()) {
    if (v.x() > -1e-9) {
      EXPECT_NEAR(v.z(), 0.0, kTol_m) << "a floor vertex at the edge below its inner face";
    }
  }
  const double bevel_m = kThickness_m / std::tan(30.0 * M_PI / 180.0);
  const double wedge_m3 = 0.5 * bevel_m * kThickness_m * (0.31 - 2 * kThickness_m);
  // the file's coordinates carry 1e-6 m: the wedge's length to that, over half the edge's area
  const double file_precision_m3 = 0.5 * 1e-6 * kThickness_m * 0.31;
  EXPECT_NEAR(floor.mass_properties().volume_m3,
              part_named(flat, "bottom").shape.mass_properties().volume_m3 - wedge_m3, file_precision_m3);
  for (const char* name : {"back", "top", "side_left", "side_right"}) {
    const Box a = bounds(part_named(flat, name).shape), b = bounds(part_named(bevelled, name).shape);
    EXPECT_TRUE(a.lo.isApprox(b.lo, 1e-12) && a.hi.isApprox(b.hi, 1e-12)) << name;
  }
}
