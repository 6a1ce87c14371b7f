#include "sat_oracle.h"

#include <algorithm>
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
    r.axes.push_back(axis);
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

}  // namespace dem::test
