#include "dem/overlap_cap.h"

#include <cmath>
#include <stdexcept>

namespace dem {
namespace {

constexpr int kMaxPolygon = 40;  // a face of <= 32 vertices clipped by one plane gains at most one

}  // namespace

CapIntegrals convex_cap(const PlacedConvex& x, const Vec3& u, double level_m) {
  CapIntegrals out;
  const auto v = x.world_vertices;
  if (v.size() > 32) throw std::length_error("convex_cap: more than 32 vertices");
  double height[32];
  bool any = false;
  for (size_t i = 0; i < v.size(); ++i) {
    height[i] = v[i].dot(u) - level_m;
    any = any || height[i] > 0.0;
  }
  if (!any) return out;
  // reference point on the cutting plane: the cut face then adds no volume
  const Vec3 r = x.pose.position_m + (level_m - x.pose.position_m.dot(u)) * u;
  Vec3 first = Vec3::Zero();
  Vec3 vector_area = Vec3::Zero();
  for (const auto& face : x.shape->faces()) {
    // Sutherland-Hodgman against one plane: keep height >= 0
    Vec3 poly[kMaxPolygon];
    int k = 0;
    const size_t nf = face.size();
    bool face_above = false;
    for (size_t i = 0; i < nf; ++i) face_above = face_above || height[face[i]] > 0.0;
    if (!face_above) continue;
    for (size_t i = 0; i < nf; ++i) {
      const int p = face[i], q = face[(i + 1) % nf];
      const double hp = height[p], hq = height[q];
      if (hp >= 0.0) poly[k++] = v[p] - r;
      if ((hp >= 0.0) != (hq >= 0.0)) {
        const double t = hp / (hp - hq);
        poly[k++] = (v[p] - r) + t * (v[q] - v[p]);
      }
    }
    for (int i = 1; i + 1 < k; ++i) {
      const double vol = poly[0].dot(poly[i].cross(poly[i + 1])) / 6.0;
      out.volume_m3 += vol;
      first += vol * (poly[0] + poly[i] + poly[i + 1]) / 4.0;
      vector_area += 0.5 * (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]);
    }
  }
  if (out.volume_m3 > 0.0) out.centroid_m = r + first / out.volume_m3;
  // the closed cap has zero total vector area: the cut's area is what the rest shows along u
  out.section_area_m2 = std::abs(vector_area.dot(u));
  return out;
}

ContactPatch contact_patch(const PlacedConvex& a, const PlacedConvex& b, const Vec3& n, double top_a_m,
                           double bottom_b_m) {
  const CapIntegrals cap_a = convex_cap(a, n, bottom_b_m);
  const CapIntegrals cap_b = convex_cap(b, -n, -top_a_m);
  const CapIntegrals& cap = cap_a.volume_m3 <= cap_b.volume_m3 ? cap_a : cap_b;
  ContactPatch out;
  out.volume_m3 = cap.volume_m3;
  out.area_m2 = cap.section_area_m2;
  const double mid = 0.5 * (top_a_m + bottom_b_m);
  out.point_m = cap.centroid_m + (mid - cap.centroid_m.dot(n)) * n;
  return out;
}

}  // namespace dem
