#include "test_scenes.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace render_test {

namespace {

dem::ConvexPolyhedron principal(std::vector<dem::Vec3> points) {
  return dem::to_principal_frame(dem::ConvexPolyhedron::hull(points)).shape;
}

// deterministic pseudo-random orientation from an index
dem::Quat orientation_of(int i) {
  const double a = 0.7 * i, b = 1.3 * i + 0.4, c = 2.1 * i + 1.1;
  return (Eigen::AngleAxisd(a, dem::Vec3::UnitZ()) * Eigen::AngleAxisd(b, dem::Vec3::UnitY()) *
          Eigen::AngleAxisd(c, dem::Vec3::UnitX()));
}

}  // namespace

std::vector<dem::ConvexPolyhedron> six_prototypes() {
  return {principal({{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}),
          principal({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}),
          principal({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1.6}}),
          principal({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0},
                     {-0.6, -0.6, 1.2}, {0.6, -0.6, 1.2}, {0.6, 0.6, 1.2}, {-0.6, 0.6, 1.2}}),
          principal({{0, 0, 0}, {2.4, 0, 0}, {0.5, 1.6, 0}, {2.9, 1.6, 0},
                     {0.3, 0.2, 1.0}, {2.7, 0.2, 1.0}, {0.8, 1.8, 1.0}, {3.2, 1.8, 1.0}}),
          principal({{1.2, 0, 0}, {-1.2, 0, 0}, {0, 0.9, 0}, {0, -0.9, 0}, {0, 0, 0.7}, {0, 0, -0.7}})};
}

void write_bucket_obj(const std::string& path) {
  // plates as boxes (8 corners, 6 quads), one OBJ object each, like assets/bucket.obj will be
  std::ofstream out(path);
  out << "# five-plate test bucket, m; cutting edge at the origin, pile towards +x\n";
  int base = 1;
  auto plate = [&](const char* name, dem::Vec3 lo, dem::Vec3 hi) {
    out << "o " << name << "\n";
    for (int i = 0; i < 8; ++i)
      out << "v " << ((i & 1) ? hi.x() : lo.x()) << ' ' << ((i & 2) ? hi.y() : lo.y()) << ' '
          << ((i & 4) ? hi.z() : lo.z()) << "\n";
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : q)
      out << "f " << base + f[0] << ' ' << base + f[1] << ' ' << base + f[2] << ' ' << base + f[3] << "\n";
    base += 8;
  };
  const double w = 0.155, t = 0.005;
  plate("bottom", {-0.14, -w, 0.0}, {0.0, w, t});
  plate("back", {-0.14 - t, -w, 0.0}, {-0.14, w, 0.16});
  plate("top", {-0.14, -w, 0.16 - t}, {-0.07, w, 0.16});
  plate("side_left", {-0.14, -w - t, 0.0}, {0.0, -w, 0.16});
  plate("side_right", {-0.14, w, 0.0}, {0.0, w + t, 0.16});
}

const std::string& bucket_obj_path() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / "bucketdem_render_tests";
    std::filesystem::create_directories(dir);
    const std::string p = (dir / "bucket.obj").string();
    write_bucket_obj(p);
    return p;
  }();
  return path;
}

render::FrameScene small_pile_scene(const PileOptions& o) {
  render::FrameScene scene;
  scene.prototypes = six_prototypes();
  scene.prototype_names = {"cube", "tetrahedron", "pyramid", "frustum", "parallelepiped", "octahedron"};
  // a 2-D triangle of particles, three deep across the bin, like a pile's section
  int index = 0;
  for (int row = 0; row < o.columns / 2; ++row)
    for (int col = 0; col < o.columns - 2 * row; ++col)
      for (int depth = 0; depth < 3; ++depth, ++index) {
        render::ParticleInstance p;
        p.prototype = index % 6;
        p.position_m = {0.05 + (col + row + 0.5) * o.size_m, (depth - 1) * 1.2 * o.size_m, (row + 0.5) * o.size_m};
        p.orientation = orientation_of(index);
        p.size_m = o.size_m * 0.9;
        p.speed_m_per_s = 0.02 * col;
        scene.particles.push_back(p);
      }
  render::ToolMesh bucket;
  bucket.mesh_path = bucket_obj_path();
  bucket.pose.position_m = {o.bucket_x_m, 0.0, 0.01};
  scene.tools.push_back(bucket);
  for (double y : {-0.18, 0.18}) scene.bin_plates.push_back({{0.15, y, 0.15}, {0.42, 0.004, 0.15}, dem::Quat::Identity()});
  scene.time_s = 8.8;
  for (int i = 0; i <= 88; ++i) {
    const double t = 0.1 * i;
    scene.simulated_forces.push_back({t, 150.0 * (1.0 - std::exp(-t / 2.0)), -40.0 + 8.0 * t});
  }
  for (int i = 0; i <= 120; ++i) {
    const double t = 0.1 * i;
    scene.measured_forces.push_back({t, 170.0 * (1.0 - std::exp(-t / 2.5)), -20.0 + 9.0 * t});
  }
  scene.plot_time_range_s = std::array<double, 2>{0.0, 12.0};
  return scene;
}

render::RenderSettings small_settings() {
  render::RenderSettings s;
  s.width_px = 320;
  s.height_px = 240;
  s.shadow_map_px = 1024;
  return s;
}

render::FrameScene large_pile_scene(int particle_count) {
  render::FrameScene scene;
  scene.prototypes = six_prototypes();
  // a trimmed pile 0.6 m wide: box of 0.4 m then a 31 degree slope, H = 0.31 m
  const double d = 0.0165, height = 0.31, slope = std::tan(31.0 * std::numbers::pi / 180.0);
  int index = 0;
  for (int k = 0; index < particle_count && k < 100; ++k)
    for (int j = 0; j < int(0.6 / d) && index < particle_count; ++j)
      for (int i = 0; i < 100 && index < particle_count; ++i) {
        const double x = (i + 0.5) * d, z = (k + 0.5) * d;
        const double surface = x < 0.4 ? height : height - (x - 0.4) * slope;
        if (z > surface) continue;
        render::ParticleInstance p;
        p.prototype = index % 6;
        // staggered like a random packing: on a plain lattice each grain would sit exactly behind
        // the one in front of it along the side view's line of sight, which no real pile does
        const double jx = 0.3 * d * std::sin(12.9898 * index + 1.0), jz = 0.3 * d * std::sin(78.233 * index + 2.0);
        p.position_m = {x + jx, -0.3 + (j + 0.5) * d, z + jz};
        p.orientation = orientation_of(index);
        p.size_m = 0.9 * d;
        scene.particles.push_back(p);
        ++index;
      }
  render::ToolMesh bucket;
  bucket.mesh_path = bucket_obj_path();
  bucket.pose.position_m = {1.05, 0.0, 0.04};
  bucket.pose.orientation = Eigen::AngleAxisd(std::numbers::pi, dem::Vec3::UnitZ());
  scene.tools.push_back(bucket);
  for (double y : {-0.305, 0.305}) scene.bin_plates.push_back({{0.6, y, 0.2}, {0.65, 0.004, 0.2}, dem::Quat::Identity()});
  scene.time_s = 8.8;
  for (int i = 0; i <= 880; ++i) {
    const double t = 0.01 * i;
    scene.simulated_forces.push_back({t, 180.0 * std::sin(t / 3.0), -50.0 + 10.0 * t});
  }
  scene.plot_time_range_s = std::array<double, 2>{0.0, 22.0};
  return scene;
}

}  // namespace render_test
