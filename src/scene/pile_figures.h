// What is measured on a settled pile (docs/scene-format.md, "The pile's figures"):
// the slope of its free surface and its bulk unit weight away from the surface.
#pragma once

#include <vector>

#include "dem/model.h"
#include "dem/state.h"
#include "scene/bin_settings.h"

namespace scene {

// Surface height along x: columns of width bin_m between min_y_m and max_y_m; a column's
// height is the median top (centroid z + size / 2) of its surface layer, the particles whose
// tops lie within layer_m of the column's highest top. The layer makes the height independent
// of the column's depth: a percentile over every particle in the column would read a fixed
// fraction of the height, and tilt every slope. Columns with no particle are left out.
struct SurfacePoint {
  double x_m, z_m;
};
std::vector<SurfacePoint> surface_profile(const dem::State& state, double min_x_m, double max_x_m, double bin_m,
                                          double min_y_m, double max_y_m, double layer_m);

// Slope of the heap that flowed out of the gate (towards -x): a least-squares line
// through the surface points whose height lies between 20 % and 80 % of H (the crest
// and the toe are curved and left out); the face may reach back into the box.
// NaN with fewer than 3 points.
struct SlopeFit {
  double angle_deg = 0.0;
  double intercept_m = 0.0;  // z of the line at x = 0
  double slope = 0.0;        // dz/dx
  int points = 0;
  double rms_residual_m = 0.0;
};
SlopeFit fit_slope(const std::vector<SurfacePoint>& profile, double height_m);

// Weight of the particles whose centroids lie in the box region / its volume (kN/m^3).
double bulk_unit_weight_kN_m3(const dem::State& state, const dem::Vec3& gravity_m_s2, const dem::Vec3& lo_m,
                              const dem::Vec3& hi_m);

// Where the bulk unit weight's region starts along x: the box's middle, or the face's crest
// (where the fitted face reaches H) when the crest lies further back, as in a box lengthened for
// a cut face, where the middle lies on the face with air above the region's top.
// Where that would leave the region shorter than clear_m (a coarse pile whose whole box is
// face), it starts at the middle, face included.
double unit_weight_region_start_x_m(const SlopeFit& slope, double height_m, const BinBodies& bin, double end_x_m,
                                    double clear_m);

struct PileFigures {
  int particles = 0;
  double height_m = 0.0;
  SlopeFit slope;
  std::vector<SurfacePoint> profile;  // the surface the slope is fitted to, end wall to box
  double bulk_unit_weight_kN_m3 = 0.0;
  dem::Vec3 unit_weight_region_lo_m = dem::Vec3::Zero(), unit_weight_region_hi_m = dem::Vec3::Zero();
  double solid_fraction = 0.0;  // in that region
};

// The figures of a trimmed pile in the bin; largest_size_m sets the clearances
// (two sizes from walls, the floor and the surface) and the column width (1.5 sizes).
PileFigures measure_pile(const dem::Model& model, const dem::State& state, const BinBodies& bin, double height_m,
                         double largest_size_m, bool half_domain);

}  // namespace scene
