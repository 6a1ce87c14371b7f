#include "scene/vtk_particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>
#include <sstream>
#include <vector>

#include "error_message.h"
#include "scene/prototype_library.h"
#include "temp_dir.h"

namespace {

using dem::Vec3;

// Tags balance (every open tag closed in order); returns the tag names in order.
std::vector<std::string> balanced_tags(const std::string& xml) {
  std::vector<std::string> stack, seen;
  const std::regex tag(R"(<(/?)([A-Za-z]+)[^>]*?(/?)>)");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    if (m[1] == "/") {
      if (stack.empty() || stack.back() != m[2]) throw std::runtime_error("unbalanced </" + m[2].str() + ">");
      stack.pop_back();
    } else if (m[3] != "/") {
      stack.push_back(m[2]);
      seen.push_back(m[2]);
    }
  }
  if (!stack.empty()) throw std::runtime_error("unclosed <" + stack.back() + ">");
  return seen;
}

// the whitespace-separated numbers of the DataArray named name
std::vector<double> array_named(const std::string& xml, const std::string& name) {
  const size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const size_t start = xml.find('>', at) + 1;
  std::istringstream in(xml.substr(start, xml.find("</DataArray>", start) - start));
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

TEST(VtkParticles, WritesPolyDataWhoseCountsMatch) {
  const Vec3 cube[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const Vec3 tet[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<dem::ConvexPolyhedron> prototypes{dem::ConvexPolyhedron::hull(cube),
                                                      dem::ConvexPolyhedron::hull(tet)};
  const std::vector<Vec3> positions{{1, 2, 3}, {0, 0, 0}, {5, 5, 5}};
  const std::vector<dem::Quat> orientations(3, dem::Quat::Identity());
  const std::vector<double> sizes{0.5, 0.01, 0.02};
  const std::vector<int> shapes{0, 1, 0};
  const std::vector<Vec3> velocities{{3, 4, 0}, {0, 0, 0}, {0, 0, 1}};
  scene::ParticleSnapshot snap;
  snap.time_s = 1.25;
  snap.positions_m = positions;
  snap.orientations = orientations;
  snap.sizes_m = sizes;
  snap.shape_ids = shapes;
  snap.velocities_m_s = velocities;
  snap.prototypes = prototypes;

  scene_test::TempDir dir;
  const auto file = dir.path() / "particles_000001.vtp";
  scene::write_particles_vtp(file, snap);
  const std::string xml = scene_test::read_text(file);

  const auto tags = balanced_tags(xml);
  ASSERT_GE(tags.size(), 4u);
  EXPECT_EQ(tags[0], "VTKFile");
  EXPECT_NE(xml.find("type=\"PolyData\""), std::string::npos);
  const size_t points = 8 + 4 + 8, polys = 6 + 4 + 6, corners = 24 + 12 + 24;
  EXPECT_NE(xml.find("NumberOfPoints=\"" + std::to_string(points) + "\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPolys=\"" + std::to_string(polys) + "\""), std::string::npos);

  const auto offsets = array_named(xml, "offsets");
  ASSERT_EQ(offsets.size(), polys);
  EXPECT_EQ(offsets.back(), static_cast<double>(corners));
  const auto connectivity = array_named(xml, "connectivity");
  ASSERT_EQ(connectivity.size(), corners);
  for (double i : connectivity) EXPECT_LT(i, static_cast<double>(points));
  for (const char* name : {"id", "shape_id", "size_m", "speed_m_s"})
    EXPECT_EQ(array_named(xml, name).size(), polys) << name;
  EXPECT_EQ(array_named(xml, "speed_m_s").front(), 5.0);
  EXPECT_EQ(array_named(xml, "id").back(), 2.0);
  EXPECT_EQ(array_named(xml, "TIME"), std::vector<double>{1.25});

  // the first particle's points: the cube scaled by 0.5 and moved to (1, 2, 3)
  const auto xyz = [&] {
    const size_t start = xml.find('>', xml.find("<Points>") + 9) + 1;
    std::istringstream in(xml.substr(start, xml.find("</DataArray>", start) - start));
    std::vector<double> out;
    for (double v; in >> v;) out.push_back(v);
    return out;
  }();
  ASSERT_EQ(xyz.size(), 3 * points);
  for (size_t v = 0; v < 8; ++v) {
    const Vec3 expected = positions[0] + 0.5 * prototypes[0].vertices()[v];
    EXPECT_NEAR(xyz[3 * v], expected.x(), 1e-8);
    EXPECT_NEAR(xyz[3 * v + 1], expected.y(), 1e-8);
    EXPECT_NEAR(xyz[3 * v + 2], expected.z(), 1e-8);
  }
}

TEST(VtkParticles, MismatchedArraysAreRejected) {
  const std::vector<Vec3> positions{{0, 0, 0}};
  const std::vector<double> sizes{};
  scene::ParticleSnapshot snap;
  snap.positions_m = positions;
  snap.sizes_m = sizes;
  scene_test::TempDir dir;
  EXPECT_THROW(scene::write_particles_vtp(dir.path() / "x.vtp", snap), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.vtp"));
}

// --- reading back -------------------------------------------------------------------

std::vector<dem::ConvexPolyhedron> library_shapes() {
  std::vector<dem::ConvexPolyhedron> shapes;
  for (const dem::ParticleShape& s : scene::load_prototype_library(BUCKETDEM_SOURCE_DIR "/assets/prototypes.yaml"))
    shapes.push_back(s.shape);
  return shapes;
}

// a few hundred particles of every shipped prototype at random poses, sizes and speeds
struct RandomSnapshot {
  std::vector<dem::ConvexPolyhedron> prototypes = library_shapes();
  std::vector<Vec3> positions, velocities;
  std::vector<dem::Quat> orientations;
  std::vector<double> sizes;
  std::vector<int> shapes;

  explicit RandomSnapshot(int n) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < n; ++i) {
      positions.push_back({u(rng), 0.3 * u(rng), 0.2 + 0.2 * u(rng)});
      orientations.push_back(dem::Quat(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()));
      sizes.push_back(0.015 + 0.005 * u(rng));
      shapes.push_back(i % int(prototypes.size()));
      velocities.push_back({u(rng), u(rng), u(rng)});
    }
  }
  scene::ParticleSnapshot view(double time_s) const {
    return {time_s, positions, orientations, sizes, shapes, velocities, prototypes, {}, {}};
  }
};

TEST(VtkParticles, ReadingBackGivesThePosesSizesShapesAndSpeeds) {
  const RandomSnapshot snap(300);
  scene_test::TempDir dir;
  const auto file = dir.path() / "dig-0003.vtp";
  scene::write_particles_vtp(file, snap.view(3.0000001));
  const scene::ParticleSnapshotData back = scene::read_particles_vtp(file, snap.prototypes);

  EXPECT_EQ(back.time_s, 3.0000001);
  ASSERT_EQ(back.positions_m.size(), snap.positions.size());
  EXPECT_EQ(back.shape_ids, snap.shapes);
  double worst_position_m = 0, worst_angle_rad = 0, worst_speed = 0;
  for (std::size_t i = 0; i < snap.positions.size(); ++i) {
    worst_position_m = std::max(worst_position_m, (back.positions_m[i] - snap.positions[i]).norm());
    worst_angle_rad = std::max(worst_angle_rad, back.orientations[i].angularDistance(snap.orientations[i]));
    worst_speed = std::max(worst_speed, std::abs(back.speeds_m_s[i] - snap.velocities[i].norm()));
    EXPECT_NEAR(back.sizes_m[i], snap.sizes[i], 1e-8 * snap.sizes[i]);  // 9 significant digits
  }
  // 9 significant digits in the file: ~1e-9 m on the vertices, ~1e-7 rad on a 15 mm grain
  EXPECT_LT(worst_position_m, 1e-7);
  EXPECT_LT(worst_angle_rad, 1e-5);
  EXPECT_LT(worst_speed, 1e-8);

  // and written again it is the same file, up to the last printed digit
  const auto again = dir.path() / "again.vtp";
  scene::write_particles_vtp(again, {back.time_s, back.positions_m, back.orientations, back.sizes_m, back.shape_ids,
                                     {}, snap.prototypes, {}, {}});
  const scene::ParticleSnapshotData twice = scene::read_particles_vtp(again, snap.prototypes);
  for (std::size_t i = 0; i < snap.positions.size(); ++i)
    EXPECT_LT((twice.positions_m[i] - back.positions_m[i]).norm(), 1e-7);
}

TEST(VtkParticles, AnEmptySnapshotReadsBackEmpty) {
  const RandomSnapshot snap(0);
  scene_test::TempDir dir;
  scene::write_particles_vtp(dir.path() / "empty.vtp", snap.view(0.5));
  const scene::ParticleSnapshotData back = scene::read_particles_vtp(dir.path() / "empty.vtp", snap.prototypes);
  EXPECT_TRUE(back.positions_m.empty());
  EXPECT_EQ(back.time_s, 0.5);
}

TEST(VtkParticles, ReadingRejectsBadFilesNamingThem) {
  const RandomSnapshot snap(20);
  scene_test::TempDir dir;
  const auto file = dir.path() / "dig-0001.vtp";
  scene::write_particles_vtp(file, snap.view(1.0));
  const std::string good = scene_test::read_text(file);
  const auto error_reading = [&](const std::string& text, std::span<const dem::ConvexPolyhedron> prototypes) {
    const auto bad = dir.write("bad.vtp", text);
    return scene_test::error_of([&] { scene::read_particles_vtp(bad, prototypes); });
  };
  const std::string bad_file = (dir.path() / "bad.vtp").string();

  EXPECT_EQ(error_reading(good, snap.prototypes), "");
  // a prototype library in another order: the faces and vertices do not match
  std::vector<dem::ConvexPolyhedron> reordered(snap.prototypes.rbegin(), snap.prototypes.rend());
  std::string e = error_reading(good, reordered);
  EXPECT_NE(e.find(bad_file), std::string::npos) << e;
  EXPECT_NE(e.find("another prototype library"), std::string::npos) << e;
  // fewer prototypes than the file's shape ids
  e = error_reading(good, std::span(snap.prototypes).first(2));
  EXPECT_NE(e.find("has no prototype"), std::string::npos) << e;

  // a mangled number in the points
  std::string mangled = good;
  mangled.replace(mangled.find('\n', mangled.find("<Points>") + 80) + 1, 3, "x.y");
  e = error_reading(mangled, snap.prototypes);
  EXPECT_NE(e.find(bad_file + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("Points: not a number"), std::string::npos) << e;
  // cut short
  e = error_reading(good.substr(0, good.size() / 2), snap.prototypes);
  EXPECT_NE(e.find(bad_file), std::string::npos) << e;
  // an array missing
  std::string no_speed = good;
  no_speed.replace(no_speed.find("Name=\"speed_m_s\""), 16, "Name=\"velocity\"");
  EXPECT_NE(error_reading(no_speed, snap.prototypes).find("no DataArray named speed_m_s"), std::string::npos);
  // not PolyData at all
  EXPECT_NE(error_reading("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">", snap.prototypes)
                .find("not a VTK PolyData file"),
            std::string::npos);
  // a vertex moved by 1 mm: not a rigid copy of the prototype
  const RandomSnapshot one(1);
  scene::write_particles_vtp(file, one.view(0.0));
  std::string moved = scene_test::read_text(file);
  const std::size_t first = moved.find('>', moved.find("<DataArray", moved.find("<Points>"))) + 2;
  const std::size_t space = moved.find(' ', first);
  moved.replace(first, space - first, std::to_string(std::stod(moved.substr(first, space - first)) + 1e-3));
  e = error_reading(moved, one.prototypes);
  EXPECT_NE(e.find("not prototype 0 moved and turned"), std::string::npos) << e;
  // no file
  e = scene_test::error_of([&] { scene::read_particles_vtp(dir.path() / "none.vtp", snap.prototypes); });
  EXPECT_NE(e.find("none.vtp: cannot open"), std::string::npos) << e;
}

}  // namespace
