#include "scene/particle_fill.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "dem/particles.h"
#include "dem/random.h"

namespace scene {
namespace {

// the prototype with the largest deficit against its share: exact proportions
// in every prefix of the sequence, whatever the weights
int next_shape(const dem::Model& model, std::vector<double>& placed) {
  int best = 0;
  double best_deficit = -1e300;
  double total_weight = 0.0, total_placed = 0.0;
  for (size_t k = 0; k < placed.size(); ++k) {
    total_weight += model.shapes[k].weight;
    total_placed += placed[k];
  }
  for (size_t k = 0; k < placed.size(); ++k) {
    const double deficit = (total_placed + 1.0) * model.shapes[k].weight / total_weight - placed[k];
    if (deficit > best_deficit + 1e-12) {
      best_deficit = deficit;
      best = static_cast<int>(k);
    }
  }
  placed[static_cast<size_t>(best)] += 1.0;
  return best;
}

dem::Quat random_orientation(std::uint64_t seed, std::uint64_t i) {
  // uniform on SO(3) from three uniforms (Shoemake)
  const double u1 = dem::random_uniform(seed, 11, i), u2 = dem::random_uniform(seed, 12, i),
               u3 = dem::random_uniform(seed, 13, i);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
  return dem::Quat(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3)).normalized();
}

}  // namespace

FillResult fill_region(const dem::Model& model, dem::State& state, const FillRegion& region,
                       const dem::GrainSizeDistribution& gsd, double target_solid_volume_m3, std::uint64_t seed) {
  if (model.shapes.empty()) throw std::invalid_argument("fill_region: the model has no prototypes");
  if ((region.max_m - region.min_m).minCoeff() <= 0.0) throw std::invalid_argument("fill_region: empty region");
  FillResult out;
  std::vector<double> placed(model.shapes.size(), 0.0);
  // shelf cursor: along x within a row, rows along y within a layer, layers along z
  double x = region.min_m.x(), y = region.min_m.y(), z = region.min_m.z();
  double row_depth = 0.0, layer_height = 0.0;
  const std::uint64_t first = state.particles.size();
  for (std::uint64_t i = first; out.solid_volume_m3 < target_solid_volume_m3; ++i) {
    const int shape = next_shape(model, placed);
    const double size = gsd.sample_size_m(dem::random_uniform(seed, 10, i));
    const dem::Quat q = random_orientation(seed, i);
    dem::Vec3 lo = dem::Vec3::Constant(1e300), hi = dem::Vec3::Constant(-1e300);
    for (const dem::Vec3& v : model.shapes[static_cast<size_t>(shape)].shape.vertices()) {
      const dem::Vec3 w = q * (size * v);
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    const dem::Vec3 extent = hi - lo;
    if (x + extent.x() > region.max_m.x()) {  // next row
      x = region.min_m.x();
      y += row_depth + region.gap_m;
      row_depth = 0.0;
    }
    if (y + extent.y() > region.max_m.y()) {  // next layer
      y = region.min_m.y();
      z += layer_height + region.gap_m;
      layer_height = 0.0;
    }
    if (x + extent.x() > region.max_m.x() || y + extent.y() > region.max_m.y() || z + extent.z() > region.max_m.z()) {
      out.region_full = true;
      break;
    }
    const dem::Vec3 centre(x - lo.x(), y - lo.y(), z - lo.z());
    dem::add_particle(model, state, shape, size, dem::Pose{centre, q});
    x += extent.x() + region.gap_m;
    row_depth = std::max(row_depth, extent.y());
    layer_height = std::max(layer_height, extent.z());
    out.top_m = std::max(out.top_m, centre.z() + hi.z());
    out.solid_volume_m3 += size * size * size;
    ++out.placed;
  }
  return out;
}

}  // namespace scene
