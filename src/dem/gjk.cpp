#include "dem/gjk.h"

#include "dem/support.h"

namespace dem {
namespace {

// Closest point of a simplex (1 to 4 points) to the origin, as barycentric
// weights over the smallest sub-simplex that holds it. Degenerate (collinear,
// coplanar) simplices fall back to their faces or edges instead of dividing by
// a vanishing area or volume.
struct SubSimplex {
  int count = 0;
  int idx[4] = {0, 0, 0, 0};  // into the input points
  double lambda[4] = {0, 0, 0, 0};
  Vec3 v = Vec3::Zero();
  bool inside = false;  // origin inside a full tetrahedron
};

SubSimplex point_of(const Vec3* w, int i) {
  SubSimplex s;
  s.count = 1;
  s.idx[0] = i;
  s.lambda[0] = 1.0;
  s.v = w[i];
  return s;
}

SubSimplex closest_on_segment(const Vec3* w, int i, int j) {
  const Vec3 ab = w[j] - w[i];
  const double denom = ab.squaredNorm();
  const double t = denom > 0.0 ? -w[i].dot(ab) / denom : 0.0;
  if (!(t > 0.0)) return point_of(w, i);
  if (t >= 1.0) return point_of(w, j);
  SubSimplex s;
  s.count = 2;
  s.idx[0] = i;
  s.idx[1] = j;
  s.lambda[0] = 1.0 - t;
  s.lambda[1] = t;
  s.v = w[i] + t * ab;
  return s;
}

const SubSimplex& nearer(const SubSimplex& p, const SubSimplex& q) {
  return q.v.squaredNorm() < p.v.squaredNorm() ? q : p;
}

SubSimplex closest_on_triangle(const Vec3* w, int i, int j, int k) {
  const Vec3 ab = w[j] - w[i], ac = w[k] - w[i], ao = -w[i];
  const Vec3 n = ab.cross(ac);
  const double nn = n.squaredNorm();
  // sin(angle) below 1e-9: the plane is undefined, the edges hold the answer
  if (nn > 1e-18 * ab.squaredNorm() * ac.squaredNorm()) {
    const double beta = n.dot(ao.cross(ac)) / nn;
    const double gamma = n.dot(ab.cross(ao)) / nn;
    const double alpha = 1.0 - beta - gamma;
    if (alpha >= 0.0 && beta >= 0.0 && gamma >= 0.0) {
      SubSimplex s;
      s.count = 3;
      s.idx[0] = i;
      s.idx[1] = j;
      s.idx[2] = k;
      s.lambda[0] = alpha;
      s.lambda[1] = beta;
      s.lambda[2] = gamma;
      s.v = alpha * w[i] + beta * w[j] + gamma * w[k];
      return s;
    }
  }
  // projection outside the triangle: the closest point is on its boundary
  const SubSimplex e1 = closest_on_segment(w, i, j);
  const SubSimplex e2 = closest_on_segment(w, j, k);
  const SubSimplex e3 = closest_on_segment(w, k, i);
  return nearer(nearer(e1, e2), e3);
}

SubSimplex closest_on_tetrahedron(const Vec3* w) {
  const Vec3 ab = w[1] - w[0], ac = w[2] - w[0], ad = w[3] - w[0], ao = -w[0];
  const double vol = ab.dot(ac.cross(ad));
  const double scale = ab.squaredNorm() * ac.squaredNorm() * ad.squaredNorm();
  bool outside_face[4] = {true, true, true, true};  // face opposite point f
  if (vol * vol > 1e-18 * scale) {
    double l[4];
    l[1] = ao.dot(ac.cross(ad)) / vol;
    l[2] = ab.dot(ao.cross(ad)) / vol;
    l[3] = ab.dot(ac.cross(ao)) / vol;
    l[0] = 1.0 - l[1] - l[2] - l[3];
    if (l[0] >= 0.0 && l[1] >= 0.0 && l[2] >= 0.0 && l[3] >= 0.0) {
      SubSimplex s;
      s.count = 4;
      s.inside = true;
      for (int f = 0; f < 4; ++f) {
        s.idx[f] = f;
        s.lambda[f] = l[f];
      }
      return s;
    }
    for (int f = 0; f < 4; ++f) outside_face[f] = l[f] < 0.0;
  }
  // flat tetrahedron, or origin outside: nearest of the faces the origin sees
  static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  SubSimplex best;
  bool have = false;
  for (int f = 0; f < 4; ++f) {
    if (!outside_face[f]) continue;
    const SubSimplex s = closest_on_triangle(w, kFace[f][0], kFace[f][1], kFace[f][2]);
    if (!have || s.v.squaredNorm() < best.v.squaredNorm()) best = s;
    have = true;
  }
  return best;
}

SubSimplex solve(const Vec3* w, int n) {
  switch (n) {
    case 1:
      return point_of(w, 0);
    case 2:
      return closest_on_segment(w, 0, 1);
    case 3:
      return closest_on_triangle(w, 0, 1, 2);
    default:
      return closest_on_tetrahedron(w);
  }
}

// keep only the points the closest point depends on
void reduce(GjkSimplex& s, const SubSimplex& sub, double* lambda) {
  GjkSimplex out;
  out.size = sub.count;
  for (int k = 0; k < sub.count; ++k) {
    out.ia[k] = s.ia[sub.idx[k]];
    out.ib[k] = s.ib[sub.idx[k]];
    lambda[k] = sub.lambda[k];
  }
  s = out;
}

}  // namespace

GjkResult gjk_distance(std::span<const Vec3> a, std::span<const Vec3> b, const Vec3& offset_b_m,
                       const Vec3& start_dir, double length_scale_m, GjkSimplex& simplex) {
  GjkResult r;
  double h = 0.0;
  if (simplex.size == 0) {
    const Vec3 d = start_dir.squaredNorm() > 0.0 ? start_dir : Vec3::UnitX();
    simplex.size = 1;
    simplex.ia[0] = support_index(a, d, h);
    simplex.ib[0] = support_index(b, -d, h);
  }
  Vec3 w[4];
  for (int k = 0; k < simplex.size; ++k) w[k] = b[simplex.ib[k]] + offset_b_m - a[simplex.ia[k]];
  double lambda[4] = {1, 0, 0, 0};
  SubSimplex sub = solve(w, simplex.size);
  if (sub.inside) {
    r.intersecting = true;
    return r;
  }
  reduce(simplex, sub, lambda);
  Vec3 v = sub.v;
  // below this the origin is on the boundary of D as far as round-off can tell
  const double touch2 = 1e-26 * length_scale_m * length_scale_m;
  for (int it = 0; it < 64; ++it) {
    r.iterations = it + 1;
    const double vv = v.squaredNorm();
    if (vv <= touch2) {
      r.intersecting = true;
      return r;
    }
    // support of D against v
    const int ia = support_index(a, v, h);
    const int ib = support_index(b, -v, h);
    bool known = false;
    for (int k = 0; k < simplex.size; ++k) known = known || (simplex.ia[k] == ia && simplex.ib[k] == ib);
    const Vec3 wn = b[ib] + offset_b_m - a[ia];
    // no support point beyond the current one: v is the closest point of D
    if (known || vv - v.dot(wn) <= 1e-14 * vv) break;
    GjkSimplex trial = simplex;
    trial.ia[trial.size] = ia;
    trial.ib[trial.size] = ib;
    ++trial.size;
    for (int k = 0; k < trial.size; ++k) w[k] = b[trial.ib[k]] + offset_b_m - a[trial.ia[k]];
    const SubSimplex next = solve(w, trial.size);
    if (next.inside) {
      r.intersecting = true;
      return r;
    }
    // round-off stalls the descent: keep the last strict improvement
    if (!(next.v.squaredNorm() < vv)) break;
    double next_lambda[4];
    reduce(trial, next, next_lambda);
    simplex = trial;
    for (int k = 0; k < simplex.size; ++k) lambda[k] = next_lambda[k];
    v = next.v;
  }
  r.closest_m = v;
  r.distance_m = v.norm();
  r.witness_a_m = Vec3::Zero();
  r.witness_b_m = Vec3::Zero();
  for (int k = 0; k < simplex.size; ++k) {
    r.witness_a_m += lambda[k] * a[simplex.ia[k]];
    r.witness_b_m += lambda[k] * (b[simplex.ib[k]] + offset_b_m);
  }
  return r;
}

}  // namespace dem
