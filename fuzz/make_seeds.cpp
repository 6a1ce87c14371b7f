// Writes the seeds that no file of the repository provides: a checkpoint of the heap
// model (heap_model.h) in both of the checkpoint target's modes, that heap's snapshot as
// a .vtp, and a cube's corners as the hull target's point set.
// Usage: fuzz_make_seeds DIR   (writes DIR/checkpoint/, DIR/vtp/, DIR/hull_readers/)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dem/random.h"
#include "dem/step.h"
#include "heap_model.h"
#include "scene/checkpoint.h"
#include "scene/vtk_particles.h"

namespace fs = std::filesystem;

namespace {

void write(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

dem::State falling_heap(const dem::Model& model) {
  dem::State state;
  dem::init_bodies(model, state);
  for (int i = 0; i < 24; ++i) {
    const dem::Vec3 x(0.03 * (i % 4), 0.03 * ((i / 4) % 4), 0.02 + 0.03 * (i / 16));
    const dem::Quat q(Eigen::AngleAxisd(6.0 * dem::random_uniform(5, 1, i), dem::Vec3(1, 2, 3).normalized()));
    dem::add_particle(model, state, i % 6, 0.012, dem::Pose{x, q});
  }
  for (int i = 0; i < 300; ++i) dem::step(model, state);
  return state;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: fuzz_make_seeds DIR\n"), 2;
  const fs::path dir = argv[1];
  const dem::Model model = fuzz::heap_model();
  const dem::State state = falling_heap(model);

  const fs::path ckpt = dir / "heap.ckpt.tmp";
  scene::save_checkpoint(ckpt, state, fuzz::kHeapModelHash, "progress");
  const std::string bytes = read(ckpt);
  fs::remove(ckpt);
  write(dir / "checkpoint/as-is", std::string(1, '\0') + bytes);
  write(dir / "checkpoint/crc-appended", std::string(1, '\1') + bytes.substr(0, bytes.size() - 4));

  std::vector<dem::ConvexPolyhedron> prototypes;
  for (const dem::ParticleShape& s : model.shapes) prototypes.push_back(s.shape);
  const auto& p = state.particles;
  fs::create_directories(dir / "vtp");
  scene::write_particles_vtp(dir / "vtp/heap.vtp", {state.time_s, p.position_m, p.orientation, p.size_m, p.shape,
                                                     p.velocity_m_s, prototypes});

  std::string cube(1, '\2');
  for (int i = 0; i < 8; ++i) {
    const double v[3] = {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)};
    cube.append(reinterpret_cast<const char*>(v), sizeof v);
  }
  write(dir / "hull_readers/cube-points", cube);
  return 0;
}
