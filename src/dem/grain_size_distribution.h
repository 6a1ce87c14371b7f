// Grain size distribution given as points of the cumulative curve by mass
// (size, percent finer), interpolated linearly in log size.
//
// Size d (m) means the side of the cube of equal volume: a particle's volume is d^3.
// Sampling draws sizes by number so that the mass-weighted distribution of the
// drawn set follows the curve: within a segment the mass density per d is
// proportional to 1/d (linear in log d), so the number density is proportional to 1/d^4.
#pragma once

#include <vector>

namespace dem {

struct GsdPoint {
  double size_m;
  double percent_finer;  // by mass, 0..100
};

class GrainSizeDistribution {
 public:
  // Throws std::invalid_argument if sizes are not increasing and positive, or the
  // percentages not non-decreasing from 0 to 100.
  explicit GrainSizeDistribution(std::vector<GsdPoint> points);

  // size for a uniform number u in [0, 1)
  double sample_size_m(double u) const;
  double percent_finer_by_mass(double size_m) const;
  double size_at_percent_m(double percent_finer) const;  // e.g. D50
  double min_size_m() const { return points_.front().size_m; }
  double max_size_m() const { return points_.back().size_m; }
  const std::vector<GsdPoint>& points() const { return points_; }

 private:
  std::vector<GsdPoint> points_;
  std::vector<double> number_cdf_;  // cumulative number fraction at each point
};

}  // namespace dem
