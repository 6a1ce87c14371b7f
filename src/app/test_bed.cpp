#include "app/test_bed.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "dem/grain_size_distribution.h"
#include "dem/particles.h"
#include "dem/random.h"
#include "dem/time_step.h"
#include "scene/bin_settings.h"
#include "scene/checkpoint.h"
#include "scene/data_dir.h"
#include "scene/input_error.h"
#include "scene/prototype_library.h"
#include "scene/run_driver.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr int kLayers = 10;
constexpr double kPitch_m = 0.05;  // lattice pitch: twice the largest bounding radius (20 mm tetrahedron)

// an axis-aligned slab given by its centre and half extents (m)
dem::ConvexPolyhedron slab(const dem::Vec3& centre_m, const dem::Vec3& half_m) {
  return scene::box_slab(centre_m - half_m, centre_m + half_m);
}

dem::Model bed_model(const std::filesystem::path& asset_dir, int columns) {
  dem::Model m;
  m.shapes = scene::load_prototype_library(asset_dir / "prototypes.yaml");
  const double half = 0.5 * columns * kPitch_m, wall = 0.025, height = 0.5 * (kLayers + 2) * kPitch_m;
  dem::KinematicBody box;
  box.name = "box";
  box.parts.push_back({"floor", slab({0, 0, -wall}, {half + 2 * wall, half + 2 * wall, wall}), 1});
  box.parts.push_back({"wall-x-", slab({-half - wall, 0, height}, {wall, half + 2 * wall, height}), 1});
  box.parts.push_back({"wall-x+", slab({half + wall, 0, height}, {wall, half + 2 * wall, height}), 1});
  box.parts.push_back({"wall-y-", slab({0, -half - wall, height}, {half, wall, height}), 1});
  box.parts.push_back({"wall-y+", slab({0, half + wall, height}, {half, wall, height}), 1});
  m.bodies.push_back(box);
  m.domain_min_m = dem::Vec3(-half - 1, -half - 1, -1);
  m.domain_max_m = dem::Vec3(half + 1, half + 1, 2 * height + 1);
  // the paper's dt is unstable for vertex contacts of its smallest particles (see
  // dem/time_step.h); take 75 % of the critical step, rounded down to 1e-6 s
  m.dt_s = std::floor(0.75 * dem::critical_time_step_s(m, 0.010) * 1e6) / 1e6;
  return m;
}

}  // namespace

std::filesystem::path default_asset_dir() {
  if (const char* env = std::getenv("BUCKETDEM_ASSETS")) return env;
  return scene::asset_dir();
}

TestBed make_settled_bed(const std::filesystem::path& asset_dir, int particles, std::uint64_t seed,
                         const std::filesystem::path& cache_dir, bool verbose) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(particles) / kLayers)));
  TestBed bed{bed_model(asset_dir, columns), {}};
  // the cache key covers the inputs of the bed: count, seed, dt, the prototype file;
  // bump the tag when the bed recipe or the contact law changes
  std::ifstream prototypes(asset_dir / "prototypes.yaml");
  const std::string recipe = std::string(std::istreambuf_iterator<char>(prototypes), {}) +
                             std::to_string(bed.model.dt_s) + "bed-v2";
  const std::uint64_t key =
      dem::random_bits(seed, static_cast<std::uint64_t>(particles), std::hash<std::string>{}(recipe));
  const std::filesystem::path file = cache_dir / ("bed-" + std::to_string(particles) + "-" + std::to_string(seed) + ".ckpt");
  if (std::filesystem::exists(file)) {
    try {
      bed.state = scene::load_checkpoint(file, key);
      scene::check_checkpoint_fits_model(bed.state, bed.model, file);
      if (verbose) std::printf("bench: settled bed loaded from %s\n", file.string().c_str());
      return bed;
    } catch (const scene::InputError& e) {
      if (verbose) std::printf("bench: cache not usable (%s); rebuilding\n", e.what());
    }
  }
  const dem::GrainSizeDistribution gsd({{0.010, 0}, {0.014, 50}, {0.020, 100}});
  dem::State& s = bed.state;
  dem::init_bodies(bed.model, s);
  const double half = 0.5 * columns * kPitch_m;
  for (int i = 0; i < particles; ++i) {
    const int ix = i % columns, iy = (i / columns) % columns, iz = i / (columns * columns);
    const auto u = [&](int stream) { return dem::random_uniform(seed, static_cast<std::uint64_t>(stream), static_cast<std::uint64_t>(i)); };
    const dem::Vec3 axis = dem::Vec3(u(1) - 0.5, u(2) - 0.5, u(3) - 0.5).normalized();
    const dem::Pose pose{dem::Vec3(-half + kPitch_m * (ix + 0.5), -half + kPitch_m * (iy + 0.5), kPitch_m * (iz + 0.5)),
                         dem::Quat(Eigen::AngleAxisd(6.283185307179586 * u(4), axis))};
    dem::add_particle(bed.model, s, i % static_cast<int>(bed.model.shapes.size()), gsd.sample_size_m(u(5)), pose);
  }
  // settle fast: strong gravity and damping, then relax under normal gravity
  dem::Model settle = bed.model, relax = bed.model;
  settle.global_damping = relax.global_damping = 0.3;
  settle.gravity_m_s2 = dem::Vec3(0, 0, -4 * 9.81);
  relax.gravity_m_s2 = dem::Vec3(0, 0, -9.81);
  const std::int64_t settle_steps = static_cast<int>(0.25 / settle.dt_s), relax_steps = static_cast<int>(0.10 / relax.dt_s);
  scene::RunDriver driver({{"settle", &settle, scene::until_step(s.step + settle_steps)},
                           {"relax", &relax, scene::until_step(s.step + settle_steps + relax_steps)}});
  driver.add_hook([&](const dem::State& state) {
    if (verbose && (driver.stage_steps() - 1) % 1000 == 0)
      std::fprintf(stderr, "\rbench: settling bed, t = %.3f s   ", state.time_s);
  });
  driver.run(s);
  if (verbose) std::fprintf(stderr, "\n");
  s.time_s = 0.0;
  s.step = 0;
  for (auto& v : s.particles.velocity_m_s) v.setZero();
  for (auto& l : s.particles.angular_momentum_kg_m2_s) l.setZero();
  scene::create_output_folder(cache_dir);
  scene::save_checkpoint(file, s, key);
  if (verbose) std::printf("bench: settled bed saved to %s\n", file.string().c_str());
  return bed;
}

MemoryUse memory_use(const dem::State& s) {
  MemoryUse m;
  const auto bytes = [](const auto& v) { return static_cast<double>(v.size() * sizeof(v[0])); };
  const dem::Particles& p = s.particles;
  m.state_bytes = bytes(p.shape) + bytes(p.size_m) + bytes(p.mass_kg) + bytes(p.inertia_kg_m2) + bytes(p.position_m) +
                  bytes(p.orientation) + bytes(p.velocity_m_s) + bytes(p.angular_momentum_kg_m2_s) + bytes(p.force_N) +
                  bytes(p.torque_N_m) + bytes(s.neighbours.particle_pairs) + bytes(s.neighbours.part_pairs) +
                  bytes(s.neighbours.reference_position_m);
  const dem::Workspace& w = s.work;
  m.workspace_bytes = bytes(w.vertex_begin) + bytes(w.world_vertices_m) + bytes(w.angular_velocity_rad_s) +
                      bytes(w.particle_contact) + bytes(w.particle_force) + bytes(w.particle_touching) +
                      bytes(w.part_contact) + bytes(w.part_force) +
                      bytes(w.adjacency_begin) + bytes(w.adjacency) + bytes(w.part_adjacency_begin) + bytes(w.part_adjacency) +
                      bytes(w.face_begin) + bytes(w.world_face_normals) + bytes(w.world_face_offsets_m) +
                      bytes(w.travel) + bytes(w.pair_clear_until) + bytes(w.part_pair_clear_until) + bytes(w.pair_steady) +
                      bytes(w.part_pair_steady) +
                      bytes(w.part_travel);
  return m;
}

}  // namespace app
