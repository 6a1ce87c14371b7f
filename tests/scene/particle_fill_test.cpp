#include "scene/particle_fill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dem/common_plane.h"
#include "scene/prototype_library.h"

namespace scene {
namespace {

dem::Model six_shapes() {
  dem::Model m;
  m.shapes = load_prototype_library(std::filesystem::path(BUCKETDEM_SOURCE_DIR) / "assets/prototypes.yaml");
  return m;
}

const dem::GrainSizeDistribution kGsd({{0.010, 0}, {0.014, 50}, {0.020, 100}});

std::vector<dem::Vec3> world_vertices(const dem::Model& m, const dem::State& s, size_t i) {
  std::vector<dem::Vec3> out;
  for (const dem::Vec3& v : m.shapes[static_cast<size_t>(s.particles.shape[i])].shape.vertices())
    out.push_back(s.particles.position_m[i] + s.particles.orientation[i] * (s.particles.size_m[i] * v));
  return out;
}

TEST(ParticleFill, FillsToTheTargetInsideTheRegionWithoutOverlaps) {
  const dem::Model m = six_shapes();
  dem::State s;
  const FillRegion region{dem::Vec3(0, -0.1, 0), dem::Vec3(0.2, 0.1, 1.0)};
  const double target_m3 = 0.2 * 0.2 * 0.05;  // a 5 cm layer of solid
  const FillResult r = fill_region(m, s, region, kGsd, target_m3, 3);
  EXPECT_FALSE(r.region_full);
  EXPECT_GE(r.solid_volume_m3, target_m3);
  EXPECT_EQ(r.placed, s.particles.size());
  std::vector<int> count(6, 0);
  std::vector<std::vector<dem::Vec3>> verts;
  for (size_t i = 0; i < s.particles.size(); ++i) {
    ++count[static_cast<size_t>(s.particles.shape[i])];
    verts.push_back(world_vertices(m, s, i));
    for (const dem::Vec3& v : verts.back()) {
      EXPECT_TRUE((v.array() >= region.min_m.array() - 1e-12).all() && (v.array() <= region.max_m.array() + 1e-12).all());
      EXPECT_LE(v.z(), r.top_m + 1e-12);
    }
  }
  // equal numbers of the six prototypes (equal weights), within one
  for (int c : count) EXPECT_LE(std::abs(c - count[0]), 1);
  // no two particles overlap: the common plane separates every pair
  for (size_t i = 0; i < verts.size(); ++i)
    for (size_t j = i + 1; j < verts.size(); ++j) {
      if ((s.particles.position_m[i] - s.particles.position_m[j]).norm() > 0.06) continue;
      dem::PlaneCache cache;
      const dem::ContactGeometry g = dem::find_common_plane(
          {&m.shapes[static_cast<size_t>(s.particles.shape[i])].shape, {s.particles.position_m[i], s.particles.orientation[i]}, s.particles.size_m[i], verts[i]},
          {&m.shapes[static_cast<size_t>(s.particles.shape[j])].shape, {s.particles.position_m[j], s.particles.orientation[j]}, s.particles.size_m[j], verts[j]},
          cache, 0.0);
      EXPECT_FALSE(g.touching) << i << " " << j;
    }
  // the column is compact: at least three times the solid fraction of a lattice at
  // the largest bounding diameter of the same particles (the simple alternative)
  double largest_radius = 0.0;
  for (size_t i = 0; i < s.particles.size(); ++i)
    largest_radius = std::max(largest_radius, s.particles.size_m[i] *
                                                  m.shapes[static_cast<size_t>(s.particles.shape[i])].shape.bounding_radius_m());
  const double lattice_fraction = (r.solid_volume_m3 / r.placed) / std::pow(2.0 * largest_radius, 3);
  EXPECT_GT(r.solid_volume_m3 / (0.2 * 0.2 * r.top_m), 3.0 * lattice_fraction);
}

TEST(ParticleFill, StopsWhenTheRegionIsFullAndIsDeterministic) {
  const dem::Model m = six_shapes();
  dem::State a, b, c;
  const FillRegion region{dem::Vec3(0, 0, 0), dem::Vec3(0.1, 0.1, 0.1)};
  const FillResult ra = fill_region(m, a, region, kGsd, 1.0, 5);
  EXPECT_TRUE(ra.region_full);
  EXPECT_LT(ra.solid_volume_m3, 1e-3);
  fill_region(m, b, region, kGsd, 1.0, 5);
  fill_region(m, c, region, kGsd, 1.0, 6);
  EXPECT_EQ(a.particles.position_m, b.particles.position_m);
  EXPECT_EQ(a.particles.size_m, b.particles.size_m);
  EXPECT_NE(a.particles.size_m, c.particles.size_m);
}

}  // namespace
}  // namespace scene
