#include "dem/steady_face.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/support.h"

namespace dem {
namespace {

// The sine of the angle between unit x and a feature of a Gauss map (a face
// normal u, or the arc of an edge); 1 for 90 degrees or more, which is all the
// bound needs to know of far features.
double sine_to_point(const Vec3& x, const Vec3& u) {
  if (!(x.dot(u) > 0.0)) return 1.0;
  return std::min(1.0, x.cross(u).norm());
}

// the nearest face normal of a body to x (its sine and index) and the sine of
// the next nearest, all faces but `skip`
struct NearestFaces {
  double sine = 1.0, next_sine = 1.0;
  int face = -1;
};
NearestFaces nearest_face_normals(const WorldFaces& faces, const Vec3& x, int skip) {
  NearestFaces out;
  for (int f = 0; f < faces.count; ++f) {
    if (f == skip) continue;
    const double s = sine_to_point(x, faces.normal[f]);
    if (s < out.sine) {
      out.next_sine = out.sine;
      out.sine = s;
      out.face = f;
    } else {
      out.next_sine = std::min(out.next_sine, s);
    }
  }
  return out;
}

// the nearest face normal of a body to x, all faces but `skip`
double sine_to_face_normals(const WorldFaces& faces, const Vec3& x, int skip) {
  return nearest_face_normals(faces, x, skip).sine;
}

// the nearest arc of a body's Gauss map to x, all edges but `skip`. Every face
// normal ends some arc other than `skip` (a face has three edges or more), so
// the arcs' end points are the face normals, and an arc's inside counts only
// where x projects into it (not its antipode) nearer than the best so far.
double sine_to_arcs(const PlacedConvex& body, const WorldFaces& faces, const Vec3& x, int skip) {
  double s = sine_to_face_normals(faces, x, -1);
  const auto& edges = body.shape->topology().edges;
  for (size_t k = 0; k < edges.size(); ++k) {
    if (static_cast<int>(k) == skip) continue;
    const Vec3& u1 = faces.normal[edges[k].face_lo_hi];
    const Vec3& u2 = faces.normal[edges[k].face_hi_lo];
    const Vec3 pole = u1.cross(u2);
    const double along = x.dot(pole), pole2 = pole.squaredNorm();
    if (!(pole2 > 0.0) || along * along >= s * s * pole2) continue;  // its great circle is no nearer
    if (u1.cross(x).dot(pole) >= 0.0 && x.cross(u2).dot(pole) >= 0.0)
      s = std::min(s, std::abs(along) / std::sqrt(pole2));
  }
  return s;
}

// The distance (m) from point p, in the plane of face f, to the face's sides;
// <= 0 if p is not inside the face.
double distance_inside_face(const PlacedConvex& body, const WorldFaces& faces, int f, const Vec3& p) {
  const ShapeTopology& t = body.shape->topology();
  const int begin = t.face_begin[static_cast<size_t>(f)], end = t.face_begin[static_cast<size_t>(f) + 1];
  double low = INFINITY, high = -INFINITY;  // signed distances; the winding's sense decides the sign
  for (int k = begin; k < end; ++k) {
    const Vec3& p0 = body.world_vertices[static_cast<size_t>(t.face_vertex[static_cast<size_t>(k)])];
    const Vec3& p1 =
        body.world_vertices[static_cast<size_t>(t.face_vertex[static_cast<size_t>(k + 1 < end ? k + 1 : begin)])];
    const Vec3 e = p1 - p0;
    const double s = e.cross(p - p0).dot(faces.normal[f]) / e.norm();
    low = std::min(low, s);
    high = std::max(high, s);
  }
  if (low > 0.0) return low;
  if (high < 0.0) return -high;
  return 0.0;
}

// The same for the parallelogram face of B - A of edges ea (of A) and eb (of B):
// the foot of the perpendicular is the pair of nearest points of the two lines.
double distance_inside_edge_face(const PlacedConvex& a, int ea, const PlacedConvex& b, int eb) {
  const auto& ka = a.shape->topology().edges[static_cast<size_t>(ea)];
  const auto& kb = b.shape->topology().edges[static_cast<size_t>(eb)];
  const Vec3& pa = a.world_vertices[static_cast<size_t>(ka.lo)];
  const Vec3& pb = b.world_vertices[static_cast<size_t>(kb.lo)];
  const Vec3 da = a.world_vertices[static_cast<size_t>(ka.hi)] - pa;
  const Vec3 db = b.world_vertices[static_cast<size_t>(kb.hi)] - pb;
  const Vec3 w = pa - pb;
  const double aa = da.dot(da), ab = da.dot(db), bb = db.dot(db), aw = da.dot(w), bw = db.dot(w);
  const double det = aa * bb - ab * ab;  // |da x db|^2
  if (!(det > 0.0)) return 0.0;
  const double s = (ab * bw - bb * aw) / det, t = (aa * bw - ab * aw) / det;  // along da and db
  if (!(s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0)) return 0.0;
  // a side of the parallelogram runs along db at s = 0 or 1: |s da| sin(angle) away
  const double sine_times_lengths = std::sqrt(det);
  return sine_times_lengths * std::min(std::min(s, 1.0 - s) / std::sqrt(bb), std::min(t, 1.0 - t) / std::sqrt(aa));
}

// How much farther than the search's reach every edge of B lies from A: the
// smallest distance from A's centre c to an edge of B, less A's bounding radius
// R and the depth, with twice the search's relative margin (its shortcut for
// B's edges, minkowski_search.h). If positive, no edge pair can be the search's
// answer while each body's edges move by less than a third of it: the face
// normals alone compete.
double edges_of_b_clear_m(const PlacedConvex& a, const PlacedConvex& b, double depth_m) {
  const Vec3& c = a.pose.position_m;
  const double reach_m = a.scale * a.shape->bounding_radius_m() + depth_m;
  const double margin = 1.0 + 2.0 * kEdgeReachMargin;
  double nearest2_m2 = INFINITY;
  for (const ShapeTopology::Edge& e : b.shape->topology().edges) {
    const Vec3& p0 = b.world_vertices[static_cast<size_t>(e.lo)];
    const Vec3 d = b.world_vertices[static_cast<size_t>(e.hi)] - p0;
    nearest2_m2 = std::min(nearest2_m2, squared_distance_to_segment(c, p0, d));
    if (nearest2_m2 <= (reach_m * margin) * (reach_m * margin)) return 0.0;  // an edge within reach: not clear
  }
  return std::sqrt(nearest2_m2) / margin - reach_m;
}

// The largest of q.n' - margin_m over the unit n' at an angle in [theta_2, pi] from unit n
// (cos2, sin2: of theta_2), q = H n + L m (m across n): q.n' <= H cos + L sin, which
// peaks at atan2(L, H).
double far_side_peak_m(const Vec3& q, const Vec3& n, double cos2, double sin2, double margin_m) {
  const double along_m = q.dot(n), across_m = (q - along_m * n).norm();
  const double norm_q = std::hypot(along_m, across_m);
  if (!(norm_q > 0.0) || along_m / norm_q <= cos2) return norm_q - margin_m;  // the peak inside [theta_2, pi]
  return along_m * cos2 + across_m * sin2 - margin_m;
}

// Whether G(n) < limit for every n at an angle in [theta_2, pi] from n (cos2,
// sin2: of theta_2), from three bounds on G. Two are points q of B - A (G(n) <=
// q.n): t n, where the line from A's vertex mean c along n leaves B at c + t n
// (good for wide plates, whose far corners are far across), and the highest vertex
// of B less the lowest of A along n (the largest H). The third is the bodies' inner
// balls (inner_ball_gap_bound: good for two grains whose contact sits near an edge of
// its face, where the near side's cone is narrow).
bool far_side_below(const PlacedConvex& a, const PlacedConvex& b, const WorldFaces& fb, const Vec3& n, double cos2,
                    double sin2, double limit) {
  const Vec3 c = vertex_mean(a.world_vertices);
  double enter_m = -INFINITY, leave_m = INFINITY;  // the line c + t n within B
  for (int f = 0; f < fb.count; ++f) {
    const double along = fb.normal[f].dot(n), room = fb.offset_m[f] - fb.normal[f].dot(c);
    if (along > 0.0) leave_m = std::min(leave_m, room / along);
    else if (along < 0.0) enter_m = std::max(enter_m, room / along);
    else if (room < 0.0) leave_m = -INFINITY;  // parallel and outside
  }
  if (leave_m >= enter_m && cos2 < 0.0 && leave_m * cos2 < limit) return true;
  double h_m = 0.0;
  const int low_a = support_index(a.world_vertices, -n, h_m);
  const int high_b = support_index(b.world_vertices, n, h_m);
  const Vec3 q = b.world_vertices[static_cast<size_t>(high_b)] - a.world_vertices[static_cast<size_t>(low_a)];
  if (far_side_peak_m(q, n, cos2, sin2, 0.0) < limit) return true;
  const GapBound balls = inner_ball_gap_bound(a, b);
  return far_side_peak_m(balls.direction_m, n, cos2, sin2, balls.margin_m) < limit;
}

}  // namespace

Vec3 vertex_mean(std::span<const Vec3> vertices) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : vertices) c += v;
  return c / static_cast<double>(vertices.size());
}

GapBound inner_ball_gap_bound(const PlacedConvex& a, const PlacedConvex& b) {
  return {vertex_mean(b.world_vertices) - vertex_mean(a.world_vertices),
          a.scale * a.shape->inner_radius_m() + b.scale * b.shape->inner_radius_m()};
}

double steady_face_budget_m(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b,
                            const WorldFaces& fb, const MinkowskiFace& face, const Vec3& n, double gap_m,
                            int top_a, int bottom_b, double eps_m, MinkowskiFace* partner) {
  using Kind = MinkowskiFace::Kind;
  if (partner != nullptr) *partner = MinkowskiFace{};
  const double depth_m = -gap_m;
  if (!(depth_m > 0.0)) return 0.0;
  // the disc of F about the foot, and the sines of the nearest other features of
  // A's Gauss map (about n) and of -B's (B's own, about -n). Where B's edges are
  // clear of A (a plate under a particle), no edge pair competes, so only the
  // other body's face normals count, not its arcs (a grain resting on an edge).
  double disc_m = 0.0, sine_a = 1.0, sine_b = 1.0;
  double clear_m = 0.0;  // > 0: the edges of B are clear of A by 3 x clear_m of travel
  if (face.kind == Kind::kFaceOfA || face.kind == Kind::kFaceOfB) clear_m = edges_of_b_clear_m(a, b, depth_m) / 3.0;
  // with clear edges, the other body's nearest face normal as F's partner: then
  // its next nearest bounds the budget instead
  NearestFaces other;
  double paired_sine_a = 1.0, paired_sine_b = 1.0;
  switch (face.kind) {
    case Kind::kFaceOfA:  // F = (B's lowest vertex) - (face of A)
      disc_m = distance_inside_face(a, fa, face.a, b.world_vertices[static_cast<size_t>(bottom_b)] - gap_m * n);
      sine_a = paired_sine_a = sine_to_face_normals(fa, n, face.a);
      if (clear_m > 0.0) {
        other = nearest_face_normals(fb, -n, -1);
        sine_b = other.sine;
        paired_sine_b = other.next_sine;
      } else {
        sine_b = sine_to_arcs(b, fb, -n, -1);
      }
      break;
    case Kind::kFaceOfB:  // F = (face of B) - (A's highest vertex)
      disc_m = distance_inside_face(b, fb, face.b, a.world_vertices[static_cast<size_t>(top_a)] + gap_m * n);
      if (clear_m > 0.0) {
        other = nearest_face_normals(fa, n, -1);
        sine_a = other.sine;
        paired_sine_a = other.next_sine;
      } else {
        sine_a = sine_to_arcs(a, fa, n, -1);
      }
      sine_b = paired_sine_b = sine_to_face_normals(fb, -n, face.b);
      break;
    case Kind::kEdges:
      disc_m = distance_inside_edge_face(a, face.a, b, face.b);
      sine_a = sine_to_arcs(a, fa, n, face.a);
      sine_b = sine_to_arcs(b, fb, -n, face.b);
      break;
    case Kind::kNone:
      return 0.0;
  }
  if (!(disc_m > 0.0)) return 0.0;
  const double rho_a = a.scale * a.shape->inner_radius_m(), rho_b = b.scale * b.shape->inner_radius_m();
  if (!(rho_a > 0.0 && rho_b > 0.0)) return 0.0;
  constexpr double kAngleSlack = 1e-9;  // rad, for the round-off of the sines
  const bool may_pair = partner != nullptr && clear_m > 0.0 && other.face >= 0;
  // theta_1 = acos(D / rho0) - acos(T / rho0) <= (T - D) / sqrt(rho0^2 - T^2),
  // T = D + 2 delta + eps; with T kept under the middle of D and rho0 the root is >= S
  const double rho0 = std::hypot(depth_m, disc_m);
  const double t_cap = 0.5 * (depth_m + rho0);
  const double s = std::sqrt((rho0 - t_cap) * (rho0 + t_cap));
  constexpr double kTurnPerTravel = 0.5 * std::numbers::pi;  // rad per (m / inradius)
  const double by_cap = 0.5 * (t_cap - depth_m - eps_m);
  auto budget_of = [&](double sa, double sb) {
    const double by_a = (std::asin(sa) - kAngleSlack - eps_m / s) / (2.0 / s + kTurnPerTravel / rho_a);
    const double by_b = (std::asin(sb) - kAngleSlack - eps_m / s) / (2.0 / s + kTurnPerTravel / rho_b);
    return clear_m > 0.0 ? std::min({by_a, by_b, by_cap, clear_m}) : std::min({by_a, by_b, by_cap});
  };
  double budget_m = budget_of(sine_a, sine_b);
  bool paired = false;
  if (may_pair) {
    // the pair pays one more face evaluation per step: worth it for a budget twice as long
    const double paired_m = budget_of(paired_sine_a, paired_sine_b);
    if (paired_m > 2.0 * std::max(budget_m, 0.0)) budget_m = paired_m, paired = true;
  }
  if (!(budget_m > 0.0)) return 0.0;
  // the far side: between theta_2 and pi, G must stay under -T too
  const double t_m = depth_m + 2.0 * budget_m + eps_m;
  const double root = std::sqrt(std::max(0.0, (rho0 - t_m) * (rho0 + t_m)));
  const double cos2 = (depth_m * t_m - disc_m * root) / (rho0 * rho0);
  const double sin2 = (disc_m * t_m + depth_m * root) / (rho0 * rho0);
  if (!(far_side_below(a, b, fb, n, cos2, sin2, -t_m - eps_m))) return 0.0;
  if (paired) {
    *partner = face.kind == Kind::kFaceOfB
                   ? MinkowskiFace{Kind::kFaceOfA, static_cast<std::int8_t>(other.face), -1}
                   : MinkowskiFace{Kind::kFaceOfB, -1, static_cast<std::int8_t>(other.face)};
  }
  return budget_m;
}

bool budget_worth_computing(const SteadyRecord& record, std::int64_t travelled, double step_m) {
  if (record.until == kNoClearance) return true;
  const double last_m = static_cast<double>(record.until - record.since) * kTravelUnit_m;
  const double since_m = static_cast<double>(travelled - record.since) * kTravelUnit_m;
  return last_m >= step_m || since_m >= kBudgetRetrySteps * step_m;
}

SteadyFace steady_face_request(const SteadyRecord& record, std::int64_t travelled) {
  SteadyFace s;
  s.face = record.face;
  s.partner = record.partner;
  s.usable = travelled <= record.until;
  s.want_budget = s.usable && record.until - travelled < travelled - record.since;
  return s;
}

void update_steady_record(const SteadyFace& steady, std::int64_t travelled, double coordinate_scale_m,
                          SteadyRecord& record) {
  if (steady.outcome == SteadyFace::Outcome::kDropped) {
    record.until = kNoClearance;
    return;
  }
  if (!(steady.budget_m >= 0.0)) return;  // used, its budget unchanged
  const std::int64_t units = clearance_units(steady.budget_m, coordinate_scale_m);
  record.since = travelled;
  if (steady.outcome == SteadyFace::Outcome::kUsed && record.until >= travelled + units)
    return;  // the old budget lasts longer: it holds for the old face (and partner)
  record.face = steady.face;
  record.partner = steady.partner;
  // a search that found no budget: not usable (the reading grows every step), and the
  // record says how long its last budget was
  record.until = steady.outcome == SteadyFace::Outcome::kRenewed && units <= 0 ? travelled - 1 : travelled + units;
}

}  // namespace dem
