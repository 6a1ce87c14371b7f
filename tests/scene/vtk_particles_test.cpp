#include "scene/vtk_particles.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <vector>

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

}  // namespace
