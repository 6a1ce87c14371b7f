#include "sat_oracle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace dem::test {
namespace {

struct Interval {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
};

Interval project(const ConvexPolyhedron& body, const Vec3& u, double shift) {
  Interval iv;
  for (const Vec3& v : body.vertices()) {
    const double x = u.dot(v) + shift;
    iv.lo = std::min(iv.lo, x);
    iv.hi = std::max(iv.hi, x);
  }
  return iv;
}

}  // namespace

double sat_overlap_along(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& n,
                         const Vec3& b_offset_m) {
  const Interval ia = project(a, n, 0.0);
  const Interval ib = project(b, n, n.dot(b_offset_m));
  return ia.hi - ib.lo;
}

SatResult sat_query(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& b_offset_m) {
  std::vector<Vec3> candidates;
  for (const Vec3& n : a.face_normals()) candidates.push_back(n);
  for (const Vec3& n : b.face_normals()) candidates.push_back(n);
  for (const auto& ea : a.edges()) {
    const Vec3 da = a.vertices()[ea.b] - a.vertices()[ea.a];
    for (const auto& eb : b.edges()) {
      const Vec3 db = b.vertices()[eb.b] - b.vertices()[eb.a];
      const Vec3 c = da.cross(db);
      // (nearly) parallel edges: their cross product has no reliable direction,
      // and the face normals next to them cover that contact
      if (c.norm() <= 1e-8 * da.norm() * db.norm()) continue;
      candidates.push_back(c.normalized());
    }
  }
  SatResult r;
  r.touching = true;
  r.depth_m = std::numeric_limits<double>::infinity();
  for (const Vec3& u : candidates) {
    const Interval ia = project(a, u, 0.0);
    const Interval ib = project(b, u, u.dot(b_offset_m));
    // B on the +u side needs a.hi - b.lo of overlap to be pushed apart, on the -u side b.hi - a.lo
    const double plus = ia.hi - ib.lo;
    const double minus = ib.hi - ia.lo;
    const SatAxis axis = plus <= minus ? SatAxis{u, plus} : SatAxis{-u, minus};
    // both orientations are kept: with B centred in A they can tie
    r.axes.push_back(SatAxis{u, plus});
    r.axes.push_back(SatAxis{-u, minus});
    if (axis.depth_m <= 0.0) r.touching = false;
    if (axis.depth_m < r.depth_m) {
      r.depth_m = axis.depth_m;
      r.normal = axis.normal;
    }
  }
  if (!r.touching) {
    r.depth_m = 0.0;
    r.normal = Vec3::Zero();
  }
  return r;
}

Check compare(const SatResult& o, bool touching, double gap_m, const Vec3& normal) {
  Check c;
  if (touching != o.touching) {
    c.ok = false;
    c.why = touching ? "fast path touching, oracle separated" : "fast path separated, oracle touching";
    return c;
  }
  if (!touching) return c;
  c.depth_err_m = std::abs(-gap_m - o.depth_m);
  c.angle_err_rad = M_PI;
  for (const SatAxis& ax : o.axes) {
    if (ax.depth_m > o.depth_m + kDepthTolM) continue;
    const double ang = std::atan2(ax.normal.cross(normal).norm(), ax.normal.dot(normal));
    c.angle_err_rad = std::min(c.angle_err_rad, ang);
  }
  if (c.depth_err_m > kDepthTolM) {
    c.ok = false;
    c.why = "depth " + std::to_string(-gap_m) + " m vs oracle " + std::to_string(o.depth_m) + " m";
  } else if (c.angle_err_rad > kAngleTolRad) {
    c.ok = false;
    c.why = "normal off every near-optimal axis by " + std::to_string(c.angle_err_rad) + " rad";
  }
  return c;
}

void Tally::add(const Check& c, bool t) {
  ++pairs;
  touching += t;
  failures += !c.ok;
  worst_depth_m = std::max(worst_depth_m, c.depth_err_m);
  worst_angle_rad = std::max(worst_angle_rad, c.angle_err_rad);
}

std::string Tally::str() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d pairs, %d touching, %d disagreements, worst depth error %.3g m, worst normal error %.3g rad",
                pairs, touching, failures, worst_depth_m, worst_angle_rad);
  return buf;
}

}  // namespace dem::test
