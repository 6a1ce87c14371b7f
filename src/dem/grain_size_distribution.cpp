#include "dem/grain_size_distribution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dem {
namespace {

double inv_cube(double d) { return 1.0 / (d * d * d); }

}  // namespace

GrainSizeDistribution::GrainSizeDistribution(std::vector<GsdPoint> points) : points_(std::move(points)) {
  if (points_.size() < 2) throw std::invalid_argument("a grain size distribution needs at least two points");
  for (size_t i = 0; i < points_.size(); ++i) {
    const GsdPoint& p = points_[i];
    if (!(p.size_m > 0.0)) throw std::invalid_argument("grain sizes must be > 0 m");
    if (p.percent_finer < 0.0 || p.percent_finer > 100.0)
      throw std::invalid_argument("percent finer must lie in [0, 100]");
    if (i > 0 && !(p.size_m > points_[i - 1].size_m))
      throw std::invalid_argument("grain sizes must increase (point " + std::to_string(i + 1) + ")");
    if (i > 0 && p.percent_finer < points_[i - 1].percent_finer)
      throw std::invalid_argument("percent finer must not decrease (point " + std::to_string(i + 1) + ")");
  }
  if (points_.front().percent_finer != 0.0 || points_.back().percent_finer != 100.0)
    throw std::invalid_argument("the curve must start at 0 % and end at 100 % finer");

  // number weight of segment k: integral of (dF/dln d) d^-4 dd, up to a common factor
  number_cdf_.assign(points_.size(), 0.0);
  for (size_t k = 0; k + 1 < points_.size(); ++k) {
    const double lo = points_[k].size_m, hi = points_[k + 1].size_m;
    const double mass_fraction = (points_[k + 1].percent_finer - points_[k].percent_finer) / 100.0;
    const double w = mass_fraction / std::log(hi / lo) * (inv_cube(lo) - inv_cube(hi)) / 3.0;
    number_cdf_[k + 1] = number_cdf_[k] + w;
  }
  for (double& c : number_cdf_) c /= number_cdf_.back();
}

double GrainSizeDistribution::sample_size_m(double u) const {
  const auto it = std::upper_bound(number_cdf_.begin(), number_cdf_.end(), u);
  size_t k = static_cast<size_t>(std::distance(number_cdf_.begin(), it));
  k = std::clamp<size_t>(k, 1, points_.size() - 1) - 1;
  while (number_cdf_[k + 1] == number_cdf_[k]) ++k;  // skip segments holding no mass
  const double lo = points_[k].size_m, hi = points_[k + 1].size_m;
  const double t = (u - number_cdf_[k]) / (number_cdf_[k + 1] - number_cdf_[k]);
  // inverse of the d^-4 number density within the segment
  const double inv = inv_cube(lo) - t * (inv_cube(lo) - inv_cube(hi));
  return std::clamp(std::cbrt(1.0 / inv), lo, hi);
}

double GrainSizeDistribution::percent_finer_by_mass(double size_m) const {
  if (size_m <= points_.front().size_m) return points_.front().percent_finer;
  if (size_m >= points_.back().size_m) return points_.back().percent_finer;
  size_t k = 0;
  while (points_[k + 1].size_m < size_m) ++k;
  const double t = std::log(size_m / points_[k].size_m) / std::log(points_[k + 1].size_m / points_[k].size_m);
  return points_[k].percent_finer + t * (points_[k + 1].percent_finer - points_[k].percent_finer);
}

double GrainSizeDistribution::size_at_percent_m(double percent) const {
  percent = std::clamp(percent, 0.0, 100.0);
  size_t k = 0;
  while (k + 2 < points_.size() && points_[k + 1].percent_finer < percent) ++k;
  const double p0 = points_[k].percent_finer, p1 = points_[k + 1].percent_finer;
  const double t = p1 > p0 ? (percent - p0) / (p1 - p0) : 0.0;
  return points_[k].size_m * std::pow(points_[k + 1].size_m / points_[k].size_m, t);
}

}  // namespace dem
