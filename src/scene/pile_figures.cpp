#include "scene/pile_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace scene {

std::vector<SurfacePoint> surface_profile(const dem::State& state, double min_x_m, double max_x_m, double bin_m,
                                          double min_y_m, double max_y_m, double layer_m) {
  const int columns = std::max(1, static_cast<int>(std::floor((max_x_m - min_x_m) / bin_m)));
  std::vector<std::vector<double>> tops(static_cast<size_t>(columns));
  const dem::Particles& p = state.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    const dem::Vec3& x = p.position_m[i];
    if (x.y() < min_y_m || x.y() > max_y_m || x.x() < min_x_m || x.x() >= max_x_m) continue;
    const int c = std::min(columns - 1, static_cast<int>((x.x() - min_x_m) / bin_m));
    tops[static_cast<size_t>(c)].push_back(x.z() + 0.5 * p.size_m[i]);
  }
  std::vector<SurfacePoint> out;
  for (int c = 0; c < columns; ++c) {
    std::vector<double>& t = tops[static_cast<size_t>(c)];
    if (t.empty()) continue;
    const double highest_m = *std::max_element(t.begin(), t.end());
    std::erase_if(t, [&](double z) { return z < highest_m - layer_m; });
    const size_t k = t.size() / 2;
    std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(k), t.end());
    out.push_back({min_x_m + (c + 0.5) * bin_m, t[k]});
  }
  return out;
}

SlopeFit fit_slope(const std::vector<SurfacePoint>& profile, double height_m) {
  double sx = 0, sz = 0, sxx = 0, sxz = 0;
  std::vector<SurfacePoint> used;
  for (const SurfacePoint& q : profile)
    if (q.z_m >= 0.2 * height_m && q.z_m <= 0.8 * height_m) used.push_back(q);
  SlopeFit f;
  f.points = static_cast<int>(used.size());
  if (f.points < 3) {
    f.angle_deg = f.slope = f.intercept_m = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  for (const SurfacePoint& q : used) {
    sx += q.x_m;
    sz += q.z_m;
    sxx += q.x_m * q.x_m;
    sxz += q.x_m * q.z_m;
  }
  const double n = f.points;
  f.slope = (n * sxz - sx * sz) / (n * sxx - sx * sx);
  f.intercept_m = (sz - f.slope * sx) / n;
  f.angle_deg = std::atan(std::abs(f.slope)) * 180.0 / std::numbers::pi;
  double ss = 0;
  for (const SurfacePoint& q : used) ss += std::pow(q.z_m - (f.intercept_m + f.slope * q.x_m), 2);
  f.rms_residual_m = std::sqrt(ss / n);
  return f;
}

double bulk_unit_weight_kN_m3(const dem::State& state, const dem::Vec3& gravity_m_s2, const dem::Vec3& lo_m,
                              const dem::Vec3& hi_m) {
  const dem::Particles& p = state.particles;
  double mass_kg = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const dem::Vec3& x = p.position_m[i];
    if ((x.array() >= lo_m.array()).all() && (x.array() < hi_m.array()).all()) mass_kg += p.mass_kg[i];
  }
  return mass_kg * gravity_m_s2.norm() / (hi_m - lo_m).prod() / 1000.0;
}

double unit_weight_region_start_x_m(const SlopeFit& slope, double height_m, const BinBodies& bin, double end_x_m,
                                    double clear_m) {
  const double middle_x_m = 0.5 * (bin.box_min_x_m + bin.box_max_x_m);
  if (!std::isfinite(slope.slope) || slope.slope <= 0.0) return middle_x_m;  // a level bed: no face
  // behind the crest the face stands at least as far above the region as H does
  const double crest_x_m = (height_m - slope.intercept_m) / slope.slope;
  if (crest_x_m <= middle_x_m || crest_x_m > end_x_m - clear_m) return middle_x_m;
  return crest_x_m;
}

PileFigures measure_pile(const dem::Model& model, const dem::State& state, const BinBodies& bin, double height_m,
                         double largest_size_m, bool half_domain) {
  PileFigures f;
  f.particles = static_cast<int>(state.particles.size());
  f.height_m = height_m;
  const double clear = 2.0 * largest_size_m;
  // frictionless side plates hold no grain back: the slice's whole width is measured
  const double side_clear = bin.settings.frictionless_sides ? 0.0 : clear;
  const double y0 = half_domain ? 0.0 : bin.inner_min_y_m + side_clear, y1 = bin.inner_max_y_m - side_clear;
  // the slope's face reaches back into the box (the crest recedes as the box empties), so the
  // profile runs from the end wall to the box's back plate and the height band picks the face
  f.profile =
      surface_profile(state, bin.bin_min_x_m, bin.box_max_x_m - clear, 1.5 * largest_size_m, y0, y1, largest_size_m);
  f.slope = fit_slope(f.profile, height_m);
  // a pile lower than five largest sizes keeps only H/4 off the floor and the top: two sizes
  // would leave less than one size of region (the coarse small-dig pile)
  const double clear_z = height_m < 5.0 * largest_size_m ? 0.25 * height_m : clear;
  const double end_x_m = bin.box_max_x_m - clear;
  f.unit_weight_region_lo_m = dem::Vec3(unit_weight_region_start_x_m(f.slope, height_m, bin, end_x_m, clear), y0,
                                        bin.floor_z_m + clear_z);
  f.unit_weight_region_hi_m = dem::Vec3(end_x_m, y1, height_m - clear_z);
  f.bulk_unit_weight_kN_m3 =
      bulk_unit_weight_kN_m3(state, model.gravity_m_s2, f.unit_weight_region_lo_m, f.unit_weight_region_hi_m);
  f.solid_fraction = f.bulk_unit_weight_kN_m3 * 1000.0 / (model.particle_density_kg_m3 * model.gravity_m_s2.norm());
  return f;
}

}  // namespace scene
