// Skipping the face search of a steady contact, exactly.
//
// For a pair that overlaps, the common plane is the face of B - A nearest to the
// origin (minkowski_search.h). At rest that face stays the same for many steps,
// yet the complete face search runs at every step. This bound says for how long
// it may be replaced by the evaluation of that one face, with the same result.
//
// Write G(n) = min_B x.n - max_A x.n (the gap along n); the search found the face
// F with normal n* and gap G* = -D < 0, the maximum of G over the sphere.
// 1. Motion. If A's and B's vertices have moved by at most t_A and t_B (their
//    travel odometers, separation_bound.h), every support changes by at most
//    that, so |G'(n) - G(n)| <= delta = t_A + t_B for every n; and a body whose
//    vertices moved by t turned by at most (pi / 2) t / rho, rho the radius of
//    a ball inside it (its projection on any plane holds a disc of radius rho,
//    so two vertices lie 2 rho apart across any axis).
// 2. Where the best face can go. The best face n' of the moved pair has
//    G'(n') >= G'(n*) >= G* - delta, so G(n') >= G* - 2 delta. F holds a disc of
//    radius r about the foot of the origin's perpendicular, so at an angle theta
//    from n*, G(n) <= -D cos(theta) - r sin(theta); and a far point q of B - A
//    (where the line from inside A along n* leaves B, or the highest of B
//    minus the lowest of A along n*) gives G(n) <= q.n near -n*. Both
//    together keep every direction with G >= G* - 2 delta - eps
//    within theta_1 of n*, theta_1 <= (2 delta + eps) / S (S below).
// 3. Which faces are there. The faces of B - A are the face normals of A and of
//    -B and the crossings of their arcs (edges) on the Gauss map. If every
//    feature of the two Gauss maps other than F's own stays farther than
//    theta_1 + (its body's turn) from n*, the only face within theta_1 is F.
// So while delta stays under the budget returned here, F is the best face by a
// margin eps over all others, and the complete search would return it: the
// evaluation of F alone (gap_of_minkowski_face) gives the same bits. The
// caller checks that F's gap is still negative (a pair that separated takes
// the full path) and that it passes the search's bar.
#pragma once

#include <cstdint>

#include "dem/common_plane.h"
#include "dem/minkowski_search.h"
#include "dem/separation_bound.h"
#include "dem/world_faces.h"

namespace dem {

// The travel t_A + t_B (m) during which F stays the best face of B - A by eps_m,
// for a pair that overlaps along n (unit) by -gap_m > 0 with the supports
// top_a (A's highest vertex along n) and bottom_b (B's lowest). 0: no such
// guarantee (F's foot outside F, features of the Gauss maps too near n*).
// partner, if given: where F is a face normal and B's edges are clear of A, the
// other body's face normal nearest n* may be set as F's partner (kind kNone:
// none) when that buys a longer budget; the budget then says for how long the
// best face of B - A stays one of the two, each beating every other by eps_m (a
// grain lying flat on a plate: its own face is a hair from the plate's).
double steady_face_budget_m(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b,
                            const WorldFaces& fb, const MinkowskiFace& face, const Vec3& n, double gap_m,
                            int top_a, int bottom_b, double eps_m, MinkowskiFace* partner = nullptr);

// A bound on the gap of a pair along every unit n: G(n) <= direction_m . n - margin_m.
struct GapBound {
  Vec3 direction_m;
  double margin_m;
};

// From the bodies' inner balls (radius rho about the vertex mean, inside each body):
// min_B x.n <= c_B.n - rho_B and max_A x.n >= c_A.n + rho_A, so
// G(n) <= (c_B - c_A).n - rho_A - rho_B.
GapBound inner_ball_gap_bound(const PlacedConvex& a, const PlacedConvex& b);

// the mean of a body's world vertices (m): the centre of its shape's inner ball
Vec3 vertex_mean(std::span<const Vec3> vertices);

// What the contact query does with a pair's steady face: in, whether the last
// face found may stand in for the search (its budget not spent) and whether a
// new budget is wanted; out, what happened, and the face and budget (from the
// pose of this step) where they were computed. A face that stood in is the
// best face at this step, so the bound holds from here as well: its budget can
// be renewed without a search.
struct SteadyFace {
  enum class Outcome { kDropped, kUsed, kRenewed };
  MinkowskiFace face;
  MinkowskiFace partner;  // kNone, or the face that stands in with it (the better of the two)
  bool usable = false;
  bool want_budget = false;  // when used: compute a new budget
  Outcome outcome = Outcome::kDropped;
  double budget_m = -1.0;  // < 0: not computed
  // in: whether a complete search is to be followed by a budget (budget_worth_computing)
  bool budget_after_search = true;
};

// A pair's steady face between steps, with the readings of the two bodies'
// summed travel odometers (separation_bound.h) that bound its use.
struct SteadyRecord {
  MinkowskiFace face;
  MinkowskiFace partner;  // kNone: the face stands in alone
  std::int64_t until = kNoClearance;  // the face may stand in while the reading is <= until
  std::int64_t since = 0;             // the reading when its budget was computed
};

// Whether a budget is worth computing after a complete search at odometer reading
// `travelled`, for a pair that travels about step_m (m) a step: not where the last one
// computed for it was shorter than that (features of its Gauss maps lie too near its
// face), until the pair slows down or has travelled kBudgetRetrySteps such steps since.
// Any budget, none included, is exact: this only saves the work of one that would be
// spent before it is used.
inline constexpr double kBudgetRetrySteps = 8.0;
bool budget_worth_computing(const SteadyRecord& record, std::int64_t travelled, double step_m);

// The query's request at odometer reading `travelled`: the face is usable
// within its budget, and a new budget is wanted once half of it is spent.
SteadyFace steady_face_request(const SteadyRecord& record, std::int64_t travelled);

// The record after the query: dropped, kept, or renewed from this step's pose
// (a face that stood in keeps its old budget where the new one is shorter).
// coordinate_scale_m: the size of the coordinates the budget was computed from.
void update_steady_record(const SteadyFace& steady, std::int64_t travelled, double coordinate_scale_m,
                          SteadyRecord& record);

}  // namespace dem
