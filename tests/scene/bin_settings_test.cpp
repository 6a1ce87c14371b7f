#include "scene/bin_settings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/model_settings.h"
#include "error_message.h"
#include "temp_dir.h"

namespace {

using scene::Config;
using scene_test::error_of;

const std::filesystem::path kSource(BUCKETDEM_SOURCE_DIR);

struct Aabb {
  dem::Vec3 lo = dem::Vec3::Constant(1e300), hi = dem::Vec3::Constant(-1e300);
  dem::Vec3 extent() const { return hi - lo; }
};

// measured from the built polyhedron's vertices, not from the settings
Aabb bounds(const dem::ConvexPolyhedron& p) {
  Aabb b;
  for (const dem::Vec3& v : p.vertices()) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

const dem::KinematicPart& part(const scene::BinBodies& bin, int body, const std::string& name) {
  const auto& parts = bin.bodies.at(static_cast<size_t>(body)).parts;
  const auto it = std::find_if(parts.begin(), parts.end(), [&](const dem::KinematicPart& p) { return p.name == name; });
  if (it == parts.end()) throw std::runtime_error(std::string("no part ") + name);
  return *it;
}

TEST(BinSettings, DefaultsArePapersBin) {
  const Config cfg = Config::parse("", "empty.yaml");
  const scene::BinBodies bin = scene::read_bin(cfg);
  ASSERT_EQ(bin.bodies.size(), 2u);
  EXPECT_EQ(bin.bodies[static_cast<size_t>(bin.bin_body)].name, "bin");
  EXPECT_EQ(bin.bodies[static_cast<size_t>(bin.gate_body)].name, "gate");

  // side plates: inner faces 0.60 m apart, symmetric about y = 0
  const Aabb minus_y = bounds(part(bin, bin.bin_body, "side_minus_y").shape);
  const Aabb plus_y = bounds(part(bin, bin.bin_body, "side_plus_y").shape);
  EXPECT_EQ(plus_y.lo.y() - minus_y.hi.y(), 0.60);
  EXPECT_EQ(plus_y.lo.y(), -minus_y.hi.y());
  EXPECT_EQ(plus_y.hi.z() - plus_y.lo.z(), 0.70);  // wall height, from the floor top
  EXPECT_EQ(plus_y.lo.z(), 0.0);

  // pile box: inner faces of gate and back plate 0.40 m apart
  const Aabb gate = bounds(part(bin, bin.gate_body, "gate").shape);
  const Aabb back = bounds(part(bin, bin.bin_body, "pile_box_back").shape);
  EXPECT_EQ(back.lo.x() - gate.hi.x(), 0.40);
  EXPECT_LT(gate.hi.x(), back.lo.x());  // the gate faces -x, where the bucket comes from
  // the gate closes the box: it spans the gap between the side plates, from the floor up
  EXPECT_EQ(gate.lo.y(), minus_y.hi.y());
  EXPECT_EQ(gate.hi.y(), plus_y.lo.y());
  EXPECT_EQ(gate.lo.z(), 0.0);
  EXPECT_EQ(gate.hi.z(), 0.70);

  // floor top at z = 0; end walls 2 m apart
  EXPECT_EQ(bounds(part(bin, bin.bin_body, "floor").shape).hi.z(), 0.0);
  EXPECT_EQ(bounds(part(bin, bin.bin_body, "end_plus_x").shape).lo.x() -
                bounds(part(bin, bin.bin_body, "end_minus_x").shape).hi.x(),
            2.0);

  // the ranges the pile protocol uses agree with the geometry
  EXPECT_EQ(bin.box_min_x_m, gate.hi.x());
  EXPECT_EQ(bin.box_max_x_m, back.lo.x());
  EXPECT_EQ(bin.inner_min_y_m, minus_y.hi.y());
  EXPECT_EQ(bin.inner_max_y_m, plus_y.lo.y());
  EXPECT_EQ(bin.floor_z_m, 0.0);
  EXPECT_EQ(bin.wall_top_z_m, 0.70);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(BinSettings, EveryPartIsAConvexThinPlateOfPlateMaterial) {
  const scene::BinBodies bin = scene::read_bin(Config::parse("", "empty.yaml"));
  std::vector<const dem::KinematicPart*> all;
  for (const auto& body : bin.bodies)
    for (const auto& p : body.parts) all.push_back(&p);
  EXPECT_EQ(all.size(), 7u);  // floor, 2 sides, 2 ends, back plate; gate
  for (const dem::KinematicPart* p : all) {
    SCOPED_TRACE(p->name);
    EXPECT_EQ(p->material, scene::kPlateMaterial);
    const dem::ConvexPolyhedron& s = p->shape;
    EXPECT_EQ(s.vertices().size(), 8u);
    EXPECT_EQ(s.faces().size(), 6u);
    // a box: its volume fills its bounds, and the explicit-face constructor, which
    // checks planarity, winding and convexity, accepts its faces
    const dem::Vec3 e = bounds(s).extent();
    EXPECT_NEAR(s.mass_properties().volume_m3, e.prod(), 1e-12 * e.prod());
    EXPECT_NO_THROW(dem::ConvexPolyhedron(s.vertices(), s.faces()));
    // thin: the smallest extent is the plate thickness, at most a tenth of the next
    std::array<double, 3> sorted{e.x(), e.y(), e.z()};
    std::sort(sorted.begin(), sorted.end());
    EXPECT_NEAR(sorted[0], 0.02, 1e-12);
    EXPECT_LE(10.0 * sorted[0], sorted[1]);
  }
  // no two parts overlap (they may touch): a particle between them would feel both
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t j = i + 1; j < all.size(); ++j) {
      const Aabb a = bounds(all[i]->shape), b = bounds(all[j]->shape);
      const dem::Vec3 overlap = (a.hi.cwiseMin(b.hi) - a.lo.cwiseMax(b.lo)).cwiseMax(0.0);
      EXPECT_EQ(overlap.prod(), 0.0) << all[i]->name << " and " << all[j]->name;
    }
}

TEST(BinSettings, FrictionlessSidesGiveOnlyTheSidePlatesTheMirrorMaterial) {
  const scene::BinBodies bin = scene::read_bin(Config::parse("bin: {frictionless_sides: true}\n", "s.yaml"));
  for (const auto& body : bin.bodies)
    for (const auto& p : body.parts) {
      SCOPED_TRACE(p.name);
      const bool side = p.name == "side_minus_y" || p.name == "side_plus_y";
      EXPECT_EQ(p.material, side ? scene::kSymmetryMaterial : scene::kPlateMaterial);
    }
}

TEST(BinSettings, SetOverridesChangeTheBin) {
  scene_test::TempDir dir;
  const auto file = dir.write("s.yaml", "bin: {width_m: 0.60}\n");
  const std::vector<std::string> sets{"bin.width_m=0.31", "pile_box.length_m=0.5", "pile_box.start_x_m=0.9",
                                      "bin.plate_thickness_m=0.01"};
  const Config cfg = Config::load(file, sets);
  const scene::BinBodies bin = scene::read_bin(cfg);
  const Aabb minus_y = bounds(part(bin, bin.bin_body, "side_minus_y").shape);
  const Aabb plus_y = bounds(part(bin, bin.bin_body, "side_plus_y").shape);
  EXPECT_NEAR(plus_y.lo.y() - minus_y.hi.y(), 0.31, 1e-15);
  EXPECT_NEAR(plus_y.hi.y() - plus_y.lo.y(), 0.01, 1e-15);
  const Aabb gate = bounds(part(bin, bin.gate_body, "gate").shape);
  const Aabb back = bounds(part(bin, bin.bin_body, "pile_box_back").shape);
  EXPECT_NEAR(back.lo.x(), 0.9, 1e-15);
  EXPECT_NEAR(back.lo.x() - gate.hi.x(), 0.5, 1e-15);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(BinSettings, GateIsTheOnlyPartOfItsBody) {
  // so BodyState::active = false on it removes exactly the gate
  const scene::BinBodies bin = scene::read_bin(Config::parse("", "empty.yaml"));
  ASSERT_NE(bin.gate_body, bin.bin_body);
  ASSERT_EQ(bin.bodies[static_cast<size_t>(bin.gate_body)].parts.size(), 1u);
  for (const auto& p : bin.bodies[static_cast<size_t>(bin.bin_body)].parts) EXPECT_NE(p.name, "gate");
}

TEST(BinSettings, OutOfRangeValueIsNamed) {
  const Config cfg = Config::parse("bin:\n  width_m: -0.6\n", "s.yaml");
  EXPECT_EQ(error_of([&] { scene::read_bin(cfg); }),
            "s.yaml:2:12: bin.width_m: expected a number in (0, inf), got \"-0.6\"");
  const Config thick = Config::parse("bin: {plate_thickness_m: 20}\n", "t.yaml");
  EXPECT_NE(error_of([&] { scene::read_bin(thick); })
                .find("bin.plate_thickness_m: expected a number in (0, 0.1], got \"20\""),
            std::string::npos);
  // a box that does not fit between the end walls is named at its position
  const Config past = Config::parse("pile_box:\n  start_x_m: 0.99\n", "p.yaml");
  const std::string message = error_of([&] { scene::read_bin(past); });
  EXPECT_EQ(message.rfind("p.yaml:2:14: pile_box.start_x_m: the pile box's back plate", 0), 0u) << message;
  const Config before = Config::parse("pile_box: {start_x_m: -0.6}\n", "b.yaml");
  EXPECT_NE(error_of([&] { scene::read_bin(before); }).find("pile_box.start_x_m: the gate"), std::string::npos);
}

TEST(BinSettings, UnknownKeyIsNamed) {
  const Config cfg = Config::parse("bin:\n  widht_m: 0.6\n", "s.yaml");
  scene::read_bin(cfg);
  EXPECT_EQ(error_of([&] { cfg.reject_unused(); }),
            "s.yaml:2:3: bin.widht_m: unknown key (did you mean bin.width_m?)");
}

TEST(BinSettings, ShippedBaseSceneHasThePapersBin) {
  const Config cfg = Config::load(kSource / "scenes" / "base.yaml");
  const scene::BinBodies bin = scene::read_bin(cfg);
  EXPECT_EQ(bin.settings.width_m, 0.60);
  EXPECT_EQ(bin.settings.wall_height_m, 0.70);
  EXPECT_EQ(bin.settings.box_length_m, 0.40);
  EXPECT_EQ(bin.inner_max_y_m - bin.inner_min_y_m, 0.60);
  EXPECT_EQ(bin.box_max_x_m - bin.box_min_x_m, 0.40);
}

TEST(BinSettings, EveryKeyIsDocumented) {
  const Config cfg = Config::parse("", "s.yaml");
  scene::read_bin(cfg);
  const std::string doc = scene_test::read_text(kSource / "docs" / "scene-format.md");
  ASSERT_FALSE(doc.empty());
  const auto keys = cfg.documented_keys();
  ASSERT_EQ(keys.size(), 7u);
  for (const auto& k : keys)
    EXPECT_NE(doc.find("`" + k.path + "`"), std::string::npos) << k.path << " is not in docs/scene-format.md";
}

}  // namespace
