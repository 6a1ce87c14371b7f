// The readers that feed ConvexPolyhedron::hull, and the hull itself. The first byte
// chooses: an OBJ mesh (scene::load_tool_mesh), a prototype library
// (scene::load_prototype_library), or the rest of the input as a point set of doubles,
// non-finite included. Each gives valid convex polyhedra or an input error.
#include <cmath>
#include <cstring>
#include <vector>

#include "dem/convex_polyhedron.h"
#include "fuzz_support.h"
#include "scene/prototype_library.h"
#include "scene/tool_mesh.h"

namespace {

// a polyhedron the engine can use: finite vertices and a positive finite volume
void require_valid(const dem::ConvexPolyhedron& p) {
  for (const dem::Vec3& v : p.vertices())
    if (!v.allFinite()) std::abort();
  const double volume_m3 = p.mass_properties().volume_m3;
  if (!(volume_m3 > 0.0) || !std::isfinite(volume_m3)) std::abort();
}

void hull_of_points(const unsigned char* data, size_t size) {
  std::vector<dem::Vec3> points(size / (3 * sizeof(double)));
  for (size_t i = 0; i < points.size(); ++i) std::memcpy(points[i].data(), data + i * 3 * sizeof(double), 3 * sizeof(double));
  require_valid(dem::ConvexPolyhedron::hull(points));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view rest = fuzz::as_text(data + 1, size - 1);
  fuzz::accept_or_refuse([&] {
    switch (data[0] % 3) {
      case 0:
        for (const scene::ToolPart& part : scene::load_tool_mesh(fuzz::write_input(fuzz::work_dir() / "input.obj", rest)))
          require_valid(part.shape);
        break;
      case 1:
        for (const dem::ParticleShape& shape :
             scene::load_prototype_library(fuzz::write_input(fuzz::work_dir() / "input.yaml", rest)))
          require_valid(shape.shape);
        break;
      default:
        hull_of_points(data + 1, size - 1);
    }
  });
  return 0;
}
