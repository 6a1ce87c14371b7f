// The exact skip of the face search of steady contacts (dem/steady_face.h):
// within its budget the face found stays the best face of B - A, and a run
// with the skip is bit-identical to one that searches every touching pair at
// every step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dem/common_plane.h"
#include "dem/minkowski_search.h"
#include "dem/particles.h"
#include "dem/random.h"
#include "dem/state_hash.h"
#include "dem/steady_face.h"
#include "dem/step.h"
#include "dem/support.h"
#include "dem/time_step.h"
#include "random_pairs.h"
#include "test_shapes.h"

namespace dem {
namespace {

using test::Body;

// the largest distance of a vertex from the body's centre (m)
double radius_m(const Body& body) {
  double r = 0.0;
  for (const Vec3& v : body.shape->vertices()) r = std::max(r, body.scale * v.norm());
  return r;
}

Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

// moves a body so that no vertex travels farther than travel_m: a turn about
// its centroid and a shift, sharing the travel at random
void move_by(Body& body, double travel_m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double share = u(rng);
  // a vertex at distance R moves by 2 R sin(angle / 2) when the body turns
  const double chord_m = std::min(share * travel_m, 2.0 * radius_m(body));
  const double angle = 2.0 * std::asin(chord_m / (2.0 * radius_m(body)));
  body.pose.orientation = (Quat(Eigen::AngleAxisd(angle, random_direction(rng))) * body.pose.orientation).normalized();
  body.pose.position_m += (travel_m - chord_m) * random_direction(rng);
  body.place();
}

bool same_face(const MinkowskiFace& x, const MinkowskiFace& y) {
  return x.kind == y.kind && x.a == y.a && x.b == y.b;
}

// Random overlapping pairs of the prototypes (depth 1e-5 to 1e-2 of the size):
// after any motion within the budget the complete face search returns the
// same face, and that face alone evaluates to the same bits. Motions of many
// budgets do change the face (the check can see a change).
TEST(SteadyFace, BestFaceStaysWithinTheBudget) {
  const std::vector<ParticleShape> protos = test::six_prototypes();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int with_budget = 0, checked = 0, changed_far_out = 0, tried_far_out = 0;
  double budgets_over_depth = 0.0;
  for (int trial = 0; trial < 3000; ++trial) {
    Body a, b;
    test::random_touching_pair(protos, rng, a, b);
    const AxisGap best = max_gap_over_minkowski_faces(a.placed(), b.placed());
    ASSERT_LT(best.gap_m, 0.0);
    ASSERT_NE(best.face.kind, MinkowskiFace::Kind::kNone);
    double top = 0.0, bottom = 0.0;
    const int ia = support_vertex(a.world, best.normal, top);
    const int ib = support_vertex(b.world, -best.normal, bottom);
    const double gap = -bottom - top;
    const double length = std::min(a.scale * a.shape->bounding_radius_m(), b.scale * b.shape->bounding_radius_m());
    const double budget = steady_face_budget_m(a.placed(), WorldFaces(a.placed()), b.placed(), WorldFaces(b.placed()),
                                               best.face, best.normal, gap, ia, ib, 1e-9 * length);
    ASSERT_GE(budget, 0.0);
    if (!(budget > 0.0)) continue;
    ++with_budget;
    budgets_over_depth += budget / -gap;
    for (const double times : {1.0, 1.0, 1.0, 0.3, 1000.0}) {
      Body a2 = a, b2 = b;
      const double share = u(rng);
      move_by(a2, times * share * budget, rng);
      move_by(b2, times * (1.0 - share) * budget, rng);
      const AxisGap moved = max_gap_over_minkowski_faces(a2.placed(), b2.placed());
      if (times > 1.0) {
        ++tried_far_out;
        changed_far_out += same_face(moved.face, best.face) ? 0 : 1;
        continue;
      }
      ++checked;
      ASSERT_TRUE(same_face(moved.face, best.face)) << "trial " << trial << ", " << times << " of the budget";
      const AxisGap alone =
          gap_of_minkowski_face(a2.placed(), WorldFaces(a2.placed()), b2.placed(), WorldFaces(b2.placed()), best.face);
      EXPECT_EQ(alone.normal, moved.normal) << "trial " << trial;
      EXPECT_EQ(alone.gap_m, moved.gap_m) << "trial " << trial;
    }
  }
  // most contacts of this kind have a budget, worth many steps of a settled bed
  EXPECT_GT(with_budget, 1500);
  EXPECT_GT(checked, 6000);
  EXPECT_GT(changed_far_out, tried_far_out / 20);
  RecordProperty("mean_budget_over_depth", std::to_string(budgets_over_depth / with_budget));
}

// The inner balls' bound on the gap, which the budget's far side uses, holds along every
// direction for pairs of every kind (touching, and shifted apart or deep together).
TEST(SteadyFace, InnerBallsBoundTheGapAlongEveryDirection) {
  const std::vector<ParticleShape> protos = test::six_prototypes();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Body a, b;
    test::random_touching_pair(protos, rng, a, b);
    b.pose.position_m += 0.5 * u(rng) * (b.pose.position_m - a.pose.position_m);
    b.place();
    const GapBound bound = inner_ball_gap_bound(a.placed(), b.placed());
    ASSERT_GT(bound.margin_m, 0.0);
    for (int k = 0; k < 50; ++k) {
      const Vec3 n = random_direction(rng);
      double top = 0.0, bottom = 0.0;
      support_vertex(a.world, n, top);
      support_vertex(b.world, -n, bottom);
      const double gap_m = -bottom - top;  // min over B of x.n less max over A
      ASSERT_LE(gap_m, bound.direction_m.dot(n) - bound.margin_m) << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 25000);
}

// A grain pressed into a wide plate (a particle-part pair): the plate's edges are
// far, so no edge pair competes and only the grain's face normals bound the budget,
// not its arcs; a grain lying (almost) flat gets its own face as the plate face's
// partner. Within the budget the stand-in (the face, or the better of the pair when
// they are more than eps apart) is what the search as the contact query runs it
// (filtered by the cached normal's slab, with its bar) returns, to the bit.
TEST(SteadyFace, GrainOnAPlateKeepsItsFaceWithinTheBudget) {
  const std::vector<ParticleShape> protos = test::six_prototypes();
  std::vector<Vec3> corners;
  for (int k = 0; k < 8; ++k) corners.emplace_back(k & 1 ? 0.15 : -0.15, k & 2 ? 0.15 : -0.15, k & 4 ? 0.0 : -0.02);
  const ConvexPolyhedron plate = ConvexPolyhedron::hull(corners);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // the query's search from a cached normal n (common_plane.cpp, direct_search)
  auto search = [](const Body& a, const Body& b, const Vec3& n) {
    double top = 0.0, bottom = 0.0;
    support_vertex(a.world, n, top);
    support_vertex(b.world, -n, bottom);
    const double gap = -bottom - top, length = a.scale * a.shape->bounding_radius_m();
    return max_gap_over_minkowski_faces(a.placed(), WorldFaces(a.placed()), b.placed(), WorldFaces(b.placed()), n,
                                        -bottom + gap, top - gap, gap - 1e-12 * length, true);
  };
  int with_budget = 0, paired = 0, checked = 0, checked_paired = 0, ties = 0;
  double budgets_over_depth = 0.0;
  for (int trial = 0; trial < 3000; ++trial) {
    const ConvexPolyhedron& shape = protos[rng() % protos.size()].shape;
    Quat turn = test::random_rotation(rng);
    if (trial % 2 == 1) {
      // flat on a face, tilted by 1e-14 to 1e-2 rad
      const Vec3 down = shape.face_normals()[rng() % shape.face_normals().size()];
      const Quat flat = Quat::FromTwoVectors(down, Vec3(0.0, 0.0, -1.0));
      // one in five exactly flat and square to the plate: the two faces tie to the bit
      const bool exact = trial % 10 == 1;
      const Quat yaw(Eigen::AngleAxisd(exact ? 0.0 : 6.3 * u(rng), Vec3::UnitZ()));
      const double angle = exact ? 0.0 : std::pow(10.0, -14.0 + 12.0 * u(rng));
      const Quat tilt(Eigen::AngleAxisd(angle, Vec3(u(rng) - 0.5, u(rng) - 0.5, 0.0).normalized()));
      turn = (tilt * yaw * flat).normalized();
    }
    Body a{&shape, {Vec3::Zero(), turn}, 0.01 + 0.01 * u(rng), {}};
    Body b{&plate, {Vec3::Zero(), Quat::Identity()}, 1.0, {}};
    a.place();
    b.place();
    double low = INFINITY;
    for (const Vec3& v : a.world) low = std::min(low, v.z());
    const double depth = a.scale * std::pow(10.0, -5.0 + 3.0 * u(rng));
    a.pose.position_m = Vec3(0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5), -low - depth);
    a.place();
    const AxisGap best = search(a, b, Vec3(0.0, 0.0, -1.0));
    ASSERT_LT(best.gap_m, 0.0);
    double top = 0.0, bottom = 0.0;
    const int ia = support_vertex(a.world, best.normal, top);
    const int ib = support_vertex(b.world, -best.normal, bottom);
    const double eps = 1e-9 * a.scale * a.shape->bounding_radius_m();
    MinkowskiFace partner;
    const double budget = steady_face_budget_m(a.placed(), WorldFaces(a.placed()), b.placed(), WorldFaces(b.placed()),
                                               best.face, best.normal, -bottom - top, ia, ib, eps, &partner);
    if (!(budget > 0.0)) continue;
    ++with_budget;
    const bool pair = partner.kind != MinkowskiFace::Kind::kNone;
    paired += pair ? 1 : 0;
    budgets_over_depth += budget / depth;
    // the whole budget (often enough to lift the grain off) and parts of it; last, a
    // shift without a turn, which keeps a flat grain's tilt (ties of the two faces)
    for (const double times : {1.0, 0.1, 0.01, 0.001, -0.001}) {
      Body a2 = a, b2 = b;
      if (times > 0.0) {
        const double share = u(rng);
        move_by(a2, times * share * budget, rng);
        move_by(b2, times * (1.0 - share) * budget, rng);
      } else {
        a2.pose.position_m += -times * budget * random_direction(rng);
        a2.place();
      }
      const WorldFaces fa2(a2.placed()), fb2(b2.placed());
      AxisGap alone = gap_of_minkowski_face(a2.placed(), fa2, b2.placed(), fb2, best.face);
      if (pair) {
        const AxisGap other = gap_of_minkowski_face(a2.placed(), fa2, b2.placed(), fb2, partner);
        if (!(std::abs(other.gap_m - alone.gap_m) > eps)) {  // a near-tie goes to the search
          ++ties;
          continue;
        }
        if (other.gap_m > alone.gap_m) alone = other;
      }
      // a pair that has come apart is not offered the face (the query checks its gap)
      if (!(alone.gap_m < -eps)) continue;
      const AxisGap moved = search(a2, b2, best.normal);
      ++checked;
      checked_paired += pair ? 1 : 0;
      ASSERT_TRUE(same_face(moved.face, alone.face)) << "trial " << trial << (pair ? ", paired" : "");
      EXPECT_EQ(alone.normal, moved.normal) << "trial " << trial;
      EXPECT_EQ(alone.gap_m, moved.gap_m) << "trial " << trial;
    }
  }
  EXPECT_GT(with_budget, 2000);
  EXPECT_GT(paired, 300);
  EXPECT_GT(checked, 7000);
  EXPECT_GT(checked_paired, 1000);
  // near-ties of the pair occur and go to the search (in these the search returned the
  // plate's face every time, so a face standing in alone would have passed too: the
  // partner is there for the proof, which cannot rule out the grain's face winning)
  EXPECT_GT(ties, 50);
  RecordProperty("with_budget", std::to_string(with_budget));
  RecordProperty("paired", std::to_string(paired));
  RecordProperty("checked", std::to_string(checked));
  RecordProperty("checked_paired", std::to_string(checked_paired));
  RecordProperty("ties", std::to_string(ties));
  RecordProperty("mean_budget_over_depth", std::to_string(budgets_over_depth / with_budget));
}

// After a complete search, a budget is computed unless the last one was shorter than a
// step's travel, and then once the pair has travelled kBudgetRetrySteps steps since.
TEST(SteadyFace, ABudgetShorterThanAStepWaitsBeforeTheNextIsComputed) {
  EXPECT_TRUE(budget_worth_computing(SteadyRecord{}, 0, 1e-6));  // no record yet
  // a search that found no budget leaves a record that is never usable and says so
  SteadyFace searched;
  searched.outcome = SteadyFace::Outcome::kRenewed;
  searched.budget_m = 0.0;
  SteadyRecord record;
  update_steady_record(searched, 1000, 1.0, record);
  EXPECT_FALSE(steady_face_request(record, 1000).usable);
  EXPECT_FALSE(steady_face_request(record, 1002).usable);
  const double step_m = 1e-9;  // 1000 odometer units
  EXPECT_FALSE(budget_worth_computing(record, 1002, step_m));
  EXPECT_FALSE(budget_worth_computing(record, 1000 + 7900, step_m));
  EXPECT_TRUE(budget_worth_computing(record, 1000 + 8000, step_m));
  EXPECT_TRUE(budget_worth_computing(record, 1002, 0.0));  // a pair at rest
  // a budget of two steps is worth its work at once
  searched.budget_m = 2e-9;
  update_steady_record(searched, 1000, 1.0, record);
  EXPECT_TRUE(steady_face_request(record, 1002).usable);
  EXPECT_TRUE(budget_worth_computing(record, 1002, step_m));
}

// A pour that settles on a floor: every kind of contact is born, steadies and is lost,
// grains are taken out and put in; skipping the face search (and the separated pairs)
// must change no bit, and it must happen.
TEST(SteadyFace, SettlingPourIsBitIdenticalToSearchingEveryStep) {
  test::Pour pour = test::lattice_pour(9);
  const Model& m = pour.model;
  State& s = pour.state;
  State full = s;
  long used = 0, touching = 0, used_on_floor = 0, touching_floor = 0;
  for (int i = 0; i < 6000; ++i) {
    // a record that may stand in was made since the odometers last started (not before the
    // renumbering of a removal, whose odometers were others)
    const auto& steady = s.work.pair_steady;
    for (size_t k = 0; k < steady.size() && k < s.neighbours.particle_pairs.size(); ++k) {
      const ParticlePair& p = s.neighbours.particle_pairs[k];
      const std::int64_t travelled = s.work.travel[static_cast<size_t>(p.a)] + s.work.travel[static_cast<size_t>(p.b)];
      if (travelled > steady[k].until) continue;
      ++used;
      ASSERT_LE(steady[k].since, travelled) << "a stale particle-pair record, step " << i;
    }
    const auto& on_parts = s.work.part_pair_steady;
    for (size_t k = 0; k < on_parts.size() && k < s.neighbours.part_pairs.size(); ++k) {
      const PartPair& p = s.neighbours.part_pairs[k];
      const size_t q = static_cast<size_t>(s.work.part_begin[static_cast<size_t>(p.body)] + p.part);
      const std::int64_t travelled = s.work.travel[static_cast<size_t>(p.particle)] + s.work.part_travel[q];
      if (travelled > on_parts[k].until) continue;
      ++used_on_floor;
      ASSERT_LE(on_parts[k].since, travelled) << "a stale floor record, step " << i;
    }
    // grains taken out and put in renumber the pairs (as the pile protocol's trim and drops do)
    if (i == 2500 || i == 3500) {
      for (State* x : {&s, &full}) {
        if (i == 2500) remove_particles(*x, [](int k) { return k % 7 == 3; });
        if (i == 3500) add_particle(m, *x, 2, 0.012, Pose{Vec3(0.0, 0.0, 0.15), Quat::Identity()});
      }
    }
    step(m, s);
    // the reference skips nothing: every pair tested, every touching pair searches all its faces
    full.work.pair_clear_until.clear();
    full.work.pair_steady.clear();
    full.work.part_pair_steady.clear();
    step(m, full);
    if (i % 100 == 99) {
      ASSERT_EQ(state_hash(s), state_hash(full)) << "step " << i;
    }
    for (const ContactGeometry& g : s.work.particle_contact) touching += g.touching ? 1 : 0;
    for (const ContactGeometry& g : s.work.part_contact) touching_floor += g.touching ? 1 : 0;
  }
  EXPECT_EQ(state_hash(s), state_hash(full));
  EXPECT_GT(touching_floor, 30000);
  EXPECT_GT(used_on_floor, touching_floor / 4);
  RecordProperty("steady_faces_used_on_the_floor", std::to_string(used_on_floor));
  RecordProperty("touching_floor_steps", std::to_string(touching_floor));
  EXPECT_GT(touching, 30000);     // the pour made contacts and they lasted
  EXPECT_GT(used, touching / 4);  // and many steps of them skipped the face search
  RecordProperty("steady_faces_used", std::to_string(used));
  RecordProperty("touching_pair_steps", std::to_string(touching));
}

}  // namespace
}  // namespace dem
