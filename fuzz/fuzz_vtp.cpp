// The snapshot reader (scene::read_particles_vtp) against the prototype library the
// seeds were written with.
#include <filesystem>

#include "fuzz_support.h"
#include "scene/prototype_library.h"
#include "scene/vtk_particles.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  static const std::vector<dem::ConvexPolyhedron> prototypes = [] {
    std::vector<dem::ConvexPolyhedron> p;
    for (const dem::ParticleShape& s :
         scene::load_prototype_library(std::filesystem::path(BUCKETDEM_SOURCE_DIR) / "assets/prototypes.yaml"))
      p.push_back(s.shape);
    return p;
  }();
  const auto file = fuzz::write_input(fuzz::work_dir() / "input.vtp", fuzz::as_text(data, size));
  fuzz::accept_or_refuse([&] { (void)scene::read_particles_vtp(file, prototypes); });
  return 0;
}
