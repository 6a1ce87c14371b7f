#include "dem/contact_stage.h"
#include "dem/parallel.h"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "dem/block_queue.h"
#include "dem/neighbour_search.h"
#include "dem/separation_bound.h"
#include "dem/steady_face.h"
#include "dem/world_faces.h"

namespace dem {
namespace {

PlacedConvex placed_particle(const Model& model, const State& state, int i) {
  const Workspace& w = state.work;
  const size_t k = static_cast<size_t>(i);
  const ConvexPolyhedron& shape = model.shapes[static_cast<size_t>(state.particles.shape[k])].shape;
  const size_t faces = shape.face_normals().size();
  return PlacedConvex{&shape,
                      Pose{state.particles.position_m[k], state.particles.orientation[k]},
                      state.particles.size_m[k],
                      {w.world_vertices_m.data() + w.vertex_begin[k], shape.vertices().size()},
                      {w.world_face_normals.data() + w.face_begin[k], faces},
                      {w.world_face_offsets_m.data() + w.face_begin[k], faces}};
}

PlacedConvex placed_part(const Model& model, const State& state, int body, int part) {
  const size_t q = static_cast<size_t>(state.work.part_begin[static_cast<size_t>(body)] + part);
  const auto& verts = state.work.part_world_vertices_m[q];
  const auto& normals = state.work.part_world_face_normals[q];
  const auto& offsets = state.work.part_world_face_offsets_m[q];
  return PlacedConvex{&model.bodies[static_cast<size_t>(body)].parts[static_cast<size_t>(part)].shape,
                      state.bodies[static_cast<size_t>(body)].pose, 1.0, {verts.data(), verts.size()},
                      {normals.data(), normals.size()}, {offsets.data(), offsets.size()}};
}

// the whole contact law at one touching pair: force at the contact point and the
// patch couple, from the velocities of the two material points there
struct PairMotion {
  Vec3 velocity_a_m_s, velocity_b_m_s;              // at the contact point
  Vec3 angular_velocity_a_rad_s, angular_velocity_b_rad_s;
  ContactBody body_a, body_b;
  double rotational_inertia_kg_m2, size_ref_m;
};

// a particle seen from a contact point
ContactBody contact_body(const Particles& p, size_t i, const Vec3& point_m) {
  return {1.0 / p.mass_kg[i], point_m - p.position_m[i], p.orientation[i], p.inertia_kg_m2[i].cwiseInverse()};
}

// A pair that stops touching forgets its springs. Most candidate pairs do not touch (60 % on
// the bench's bed) and were reset long ago: every touching step sets last_normal to a unit
// normal, so a zero one means nothing to reset, and the store (a cache line written back per
// pair and step: 1.5 % of the step on the 17 000 bed) is skipped.
void reset_history(ContactHistory& history) {
  if (history.last_normal != Vec3::Zero()) history = ContactHistory{};
}

ContactForce pair_force(const ContactParameters& params, double mu, const ContactGeometry& g, const PairMotion& m,
                        double dt_s, ContactHistory& history) {
  const NormalSpring spring = normal_spring(params, g, m.size_ref_m);
  ContactForce f = contact_force(params, mu, spring, g.normal, m.velocity_b_m_s - m.velocity_a_m_s, m.body_a, m.body_b,
                                 dt_s, history);
  f.torque_on_b_N_m = patch_couple(params, mu, spring, f.normal_force_N, g.normal,
                                   m.angular_velocity_b_rad_s - m.angular_velocity_a_rad_s, m.rotational_inertia_kg_m2,
                                   0.5 * m.size_ref_m, dt_s, history);
  return f;
}

// What a contact at `point` puts on its bodies, centred at centre_a and centre_b
PairLoad pair_load(const ContactForce& f, const Vec3& point, const Vec3& centre_a, const Vec3& centre_b) {
  return {f.force_on_b_N, (point - centre_a).cross(-f.force_on_b_N) - f.torque_on_b_N_m,
          (point - centre_b).cross(f.force_on_b_N) + f.torque_on_b_N_m};
}

// How fast a particle's vertices move (m/s): its centre's speed and its turn over its
// bounding radius.
double vertex_speed_m_s(const Model& model, const State& state, size_t i) {
  return state.particles.velocity_m_s[i].norm() +
         state.work.angular_velocity_rad_s[i].norm() * particle_radius_m(model, state, i);
}

// About how far a pair's vertices travel in a step (m): what a steady face's budget must
// outlast to be worth computing (steady_face.h). An estimate only: any budget, none
// included, is exact.
double pair_step_m(const Model& model, const State& state, size_t a, size_t b) {
  return model.dt_s * (vertex_speed_m_s(model, state, a) + vertex_speed_m_s(model, state, b));
}
double part_pair_step_m(const Model& model, const State& state, const PartPair& pair) {
  const size_t i = static_cast<size_t>(pair.particle);
  const BodyState& body = state.bodies[static_cast<size_t>(pair.body)];
  // the body's points near the particle
  const double reach_m = (state.particles.position_m[i] - body.pose.position_m).norm() + particle_radius_m(model, state, i);
  const double body_speed_m_s = body.velocity_m_s.norm() + body.angular_velocity_rad_s.norm() * reach_m;
  return model.dt_s * (vertex_speed_m_s(model, state, i) + body_speed_m_s);
}

// The running sum of the items' expected costs (cost(k) for item k), for weighted_block.
template <class Cost>
void running_cost(size_t n, Cost cost, std::vector<std::int64_t>& prefix) {
  prefix.resize(n + 1);
  prefix[0] = 0;
  for (size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + cost(k);
}
// A particle pair that touched at the last step runs the whole query and the contact
// law again; most others are skipped or settled by their bounding spheres. (8 levels
// the two threads' detection times on the bench's bed within 2 %.) The particle-part
// pairs count alike (measured before their separation skip: weighting the touching ones
// 8 left the bench's threads at 0.36 and 0.52 s; even, 4 % faster); the queue evens out
// the skipped ones.
constexpr std::int64_t kTouchingPairCost = 8;
std::int64_t even_cost(size_t) { return 1; }

}  // namespace

void update_world_geometry(const Model& model, State& state) {
  Particles& p = state.particles;
  Workspace& w = state.work;
  const int n = static_cast<int>(p.size());
  if (w.vertex_begin.size() != p.size() + 1) {
    w.vertex_begin.assign(p.size() + 1, 0);
    for (size_t i = 0; i < p.size(); ++i)
      w.vertex_begin[i + 1] = w.vertex_begin[i] + static_cast<int>(model.shapes[static_cast<size_t>(p.shape[i])].shape.vertices().size());
    w.world_vertices_m.assign(static_cast<size_t>(w.vertex_begin.back()), Vec3::Zero());
    w.face_begin.assign(p.size() + 1, 0);
    for (size_t i = 0; i < p.size(); ++i)
      w.face_begin[i + 1] = w.face_begin[i] + static_cast<int>(model.shapes[static_cast<size_t>(p.shape[i])].shape.face_normals().size());
    w.world_face_normals.resize(static_cast<size_t>(w.face_begin.back()));
    w.world_face_offsets_m.resize(static_cast<size_t>(w.face_begin.back()));
    // no previous vertices to measure the motion from: no pair may be skipped
    w.travel.assign(p.size(), 0);
    w.pair_clear_until.clear();
    w.part_pair_clear_until.clear();
    w.pair_steady.clear();
    w.part_pair_steady.clear();
  }
  w.angular_velocity_rad_s.resize(p.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const Mat3 R = p.orientation[k].toRotationMatrix();
    const auto& verts = model.shapes[static_cast<size_t>(p.shape[k])].shape.vertices();
    Vec3* out = w.world_vertices_m.data() + w.vertex_begin[k];
    double moved2_m2 = 0.0;  // largest squared displacement of a vertex since the last step
    for (size_t v = 0; v < verts.size(); ++v) {
      const Vec3 x = p.position_m[k] + R * (p.size_m[k] * verts[v]);
      moved2_m2 = std::max(moved2_m2, (x - out[v]).squaredNorm());
      out[v] = x;
    }
    w.travel[k] += travel_units(std::sqrt(moved2_m2));
    // the face planes every contact query of this particle needs
    const ConvexPolyhedron& shape = model.shapes[static_cast<size_t>(p.shape[k])].shape;
    for (size_t f = 0; f < shape.face_normals().size(); ++f) {
      const size_t slot = static_cast<size_t>(w.face_begin[k]) + f;
      place_face_plane(R, p.position_m[k], p.size_m[k], shape.face_normals()[f], shape.face_offsets()[f],
                       w.world_face_normals[slot], w.world_face_offsets_m[slot]);
    }
    // omega = R I^-1 R^T L
    const Vec3 body_l = R.transpose() * p.angular_momentum_kg_m2_s[k];
    w.angular_velocity_rad_s[k] = R * body_l.cwiseQuotient(p.inertia_kg_m2[k]);
  }
  w.part_begin.assign(model.bodies.size() + 1, 0);
  for (size_t b = 0; b < model.bodies.size(); ++b)
    w.part_begin[b + 1] = w.part_begin[b] + static_cast<int>(model.bodies[b].parts.size());
  w.part_world_vertices_m.resize(static_cast<size_t>(w.part_begin.back()));
  w.part_travel.resize(static_cast<size_t>(w.part_begin.back()), 0);
  w.part_world_face_normals.resize(static_cast<size_t>(w.part_begin.back()));
  w.part_world_face_offsets_m.resize(static_cast<size_t>(w.part_begin.back()));
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Mat3 R = state.bodies[b].pose.orientation.toRotationMatrix();
    for (size_t q = 0; q < model.bodies[b].parts.size(); ++q) {
      const size_t slot = static_cast<size_t>(w.part_begin[b]) + q;
      auto& out = w.part_world_vertices_m[slot];
      const ConvexPolyhedron& shape = model.bodies[b].parts[q].shape;
      const auto& verts = shape.vertices();
      // a part without previous vertices (new, or loaded) has moved by "a kilometre"
      // (and its fresh slots hold nothing to measure from)
      const bool placed_before = out.size() == verts.size();
      double moved2_m2 = placed_before ? 0.0 : INFINITY;
      out.resize(verts.size());
      for (size_t v = 0; v < verts.size(); ++v) {
        const Vec3 x = state.bodies[b].pose.to_world(verts[v]);
        if (placed_before) moved2_m2 = std::max(moved2_m2, (x - out[v]).squaredNorm());
        out[v] = x;
      }
      w.part_travel[slot] += travel_units(std::sqrt(moved2_m2));
      auto& normals = w.part_world_face_normals[slot];
      auto& offsets = w.part_world_face_offsets_m[slot];
      normals.resize(shape.face_normals().size());
      offsets.resize(shape.face_normals().size());
      for (size_t f = 0; f < normals.size(); ++f)
        place_face_plane(R, state.bodies[b].pose.position_m, 1.0, shape.face_normals()[f], shape.face_offsets()[f],
                         normals[f], offsets[f]);
    }
  }
}

void detect_contacts(const Model& model, State& state) {
  Workspace& w = state.work;
  auto& pairs = state.neighbours.particle_pairs;
  w.particle_contact.resize(pairs.size());
  // thresholds of another list (rebuilt, or loaded from a checkpoint): test every pair
  if (w.pair_clear_until.size() != pairs.size() || w.clearance_builds != state.neighbours.builds) {
    w.pair_clear_until.assign(pairs.size(), kNoClearance);
    w.part_pair_clear_until.clear();
    w.pair_steady.clear();
    w.part_pair_steady.clear();
    w.clearance_builds = state.neighbours.builds;
  }
  // no steady faces yet (another list, or cleared to search every face)
  auto& part_pairs = state.neighbours.part_pairs;
  if (w.pair_steady.size() != pairs.size()) w.pair_steady.assign(pairs.size(), SteadyRecord{});
  if (w.part_pair_steady.size() != part_pairs.size()) w.part_pair_steady.assign(part_pairs.size(), SteadyRecord{});
  if (w.part_pair_clear_until.size() != part_pairs.size()) w.part_pair_clear_until.assign(part_pairs.size(), kNoClearance);
  const int np = static_cast<int>(pairs.size());
  const bool touching_known = w.particle_touching.size() == pairs.size();
  running_cost(
      pairs.size(),
      [&](size_t k) -> std::int64_t { return touching_known && w.particle_touching[k] != 0 ? kTouchingPairCost : 1; },
      w.pair_cost_prefix);
  running_cost(part_pairs.size(), even_cost, w.part_pair_cost_prefix);
  BlockQueue queue(w.pair_cost_prefix, omp_get_max_threads());
  std::int64_t stood_in = 0;  // touching pairs whose steady face stood in for the search
#pragma omp parallel reduction(+ : stood_in) if (np >= kMinParallelItems)
  {
    const int thread = omp_get_thread_num();
    for (int first = 0, last = 0; queue.next(thread, first, last);) {
      for (int k = first; k < last; ++k) {
        ParticlePair& pair = pairs[static_cast<size_t>(k)];
        const size_t a = static_cast<size_t>(pair.a), b = static_cast<size_t>(pair.b);
        std::int64_t& clear_until = w.pair_clear_until[static_cast<size_t>(k)];
        const std::int64_t travelled = w.travel[a] + w.travel[b];
        // still apart by the last test's bound: the test would give the same answer
        // and leave the cache alone, so the last result stands (separation_bound.h)
        if (travelled < clear_until) continue;
        ContactGeometry& g = w.particle_contact[static_cast<size_t>(k)];
        const Vec3& xa = state.particles.position_m[a];
        const Vec3& xb = state.particles.position_m[b];
        const Vec3 d = xb - xa;
        const double reach = particle_radius_m(model, state, a) + particle_radius_m(model, state, b);
        const double scale_m = xa.norm() + xb.norm() + reach;
        if (d.squaredNorm() > reach * reach) {  // bounding spheres apart: nothing to search
          g = ContactGeometry{};
          clear_until = travelled + clearance_units(std::sqrt(d.squaredNorm()) - reach, scale_m);
          w.pair_steady[static_cast<size_t>(k)].until = kNoClearance;
          continue;
        }
        // the face search of a steady contact is skipped while its face's budget lasts (steady_face.h)
        SteadyFace steady = steady_face_request(w.pair_steady[static_cast<size_t>(k)], travelled);
        steady.budget_after_search = budget_worth_computing(w.pair_steady[static_cast<size_t>(k)], travelled,
                                                            pair_step_m(model, state, a, b));
        g = find_common_plane(placed_particle(model, state, pair.a), placed_particle(model, state, pair.b), pair.plane,
                              0.0, &steady);
        update_steady_record(steady, travelled, scale_m, w.pair_steady[static_cast<size_t>(k)]);
        stood_in += steady.outcome == SteadyFace::Outcome::kUsed ? 1 : 0;
        // (the gap along n moves by at most |n| times the travel: |n| is 1 but for round-off)
        clear_until = g.separated_by_cached_plane
                          ? travelled + clearance_units(g.gap_m / std::max(1.0, pair.plane.normal.norm()), scale_m)
                          : kNoClearance;
      }
    }
  }
  w.part_contact.resize(part_pairs.size());
  const int nq = static_cast<int>(part_pairs.size());
  BlockQueue part_queue(w.part_pair_cost_prefix, omp_get_max_threads());
#pragma omp parallel reduction(+ : stood_in) if (nq >= kMinParallelItems)
  {
    const int thread = omp_get_thread_num();
    for (int first = 0, last = 0; part_queue.next(thread, first, last);) {
      for (int k = first; k < last; ++k) {
        PartPair& pair = part_pairs[static_cast<size_t>(k)];
        const size_t q = static_cast<size_t>(w.part_begin[static_cast<size_t>(pair.body)] + pair.part);
        const std::int64_t travelled = w.travel[static_cast<size_t>(pair.particle)] + w.part_travel[q];
        // apart by the last test's bound: its result stands, as for the particle pairs
        std::int64_t& clear_until = w.part_pair_clear_until[static_cast<size_t>(k)];
        if (travelled < clear_until) continue;
        const PlacedConvex part = placed_part(model, state, pair.body, pair.part);
        const double scale_m = state.particles.position_m[static_cast<size_t>(pair.particle)].norm() +
                               particle_radius_m(model, state, static_cast<size_t>(pair.particle)) +
                               part.pose.position_m.norm() + part.shape->bounding_radius_m();
        SteadyFace steady = steady_face_request(w.part_pair_steady[static_cast<size_t>(k)], travelled);
        steady.budget_after_search = budget_worth_computing(w.part_pair_steady[static_cast<size_t>(k)], travelled,
                                                            part_pair_step_m(model, state, pair));
        const ContactGeometry& g = w.part_contact[static_cast<size_t>(k)] =
            find_common_plane(placed_particle(model, state, pair.particle), part, pair.plane, 0.0, &steady);
        update_steady_record(steady, travelled, scale_m, w.part_pair_steady[static_cast<size_t>(k)]);
        stood_in += steady.outcome == SteadyFace::Outcome::kUsed ? 1 : 0;
        clear_until = g.separated_by_cached_plane
                          ? travelled + clearance_units(g.gap_m / std::max(1.0, pair.plane.normal.norm()), scale_m)
                          : kNoClearance;
      }
    }
  }
  w.steady_faces_used = stood_in;
}

void compute_contact_forces(const Model& model, State& state) {
  Workspace& w = state.work;
  const Particles& p = state.particles;
  auto& pairs = state.neighbours.particle_pairs;
  w.particle_force.resize(pairs.size());
  w.particle_touching.resize(pairs.size());
  const ContactParameters& pp = model.parameters(kParticleMaterial, kParticleMaterial);
  const double pp_mu = pp.friction_coefficient();
  const int np = static_cast<int>(pairs.size());
  // the blocks of detect_contacts: each thread's pairs are in its cache already
  // (even blocks if the forces are computed without it)
  auto& part_pairs = state.neighbours.part_pairs;
  if (w.pair_cost_prefix.size() != pairs.size() + 1) running_cost(pairs.size(), even_cost, w.pair_cost_prefix);
  if (w.part_pair_cost_prefix.size() != part_pairs.size() + 1)
    running_cost(part_pairs.size(), even_cost, w.part_pair_cost_prefix);
#pragma omp parallel if (np >= kMinParallelItems)
  {
    const auto [first, last] = weighted_block(w.pair_cost_prefix, omp_get_thread_num(), omp_get_num_threads());
    for (int k = first; k < last; ++k) {
      ParticlePair& pair = pairs[static_cast<size_t>(k)];
      const ContactGeometry& g = w.particle_contact[static_cast<size_t>(k)];
      PairLoad& load = w.particle_force[static_cast<size_t>(k)];
      w.particle_touching[static_cast<size_t>(k)] = g.touching ? 1 : 0;
      if (!g.touching) {
        reset_history(pair.history);
        continue;  // its force slot is not read: accumulate_forces skips pairs not touching
      }
      const size_t a = static_cast<size_t>(pair.a), b = static_cast<size_t>(pair.b);
      const Vec3& point = g.plane_point_m;
      const double ia = p.inertia_kg_m2[a].minCoeff(), ib = p.inertia_kg_m2[b].minCoeff();
      const PairMotion motion{p.velocity_m_s[a] + w.angular_velocity_rad_s[a].cross(point - p.position_m[a]),
                              p.velocity_m_s[b] + w.angular_velocity_rad_s[b].cross(point - p.position_m[b]),
                              w.angular_velocity_rad_s[a],
                              w.angular_velocity_rad_s[b],
                              contact_body(p, a, point),
                              contact_body(p, b, point),
                              ia * ib / (ia + ib),
                              std::min(p.size_m[a], p.size_m[b])};
      load = pair_load(pair_force(pp, pp_mu, g, motion, model.dt_s, pair.history), point, p.position_m[a],
                       p.position_m[b]);
    }
  }
  w.part_force.resize(part_pairs.size());
  w.part_touching.resize(part_pairs.size());
  std::vector<double> mu(static_cast<size_t>(model.material_count));
  for (int m = 0; m < model.material_count; ++m) mu[static_cast<size_t>(m)] = model.parameters(kParticleMaterial, m).friction_coefficient();
  const int nq = static_cast<int>(part_pairs.size());
  BlockQueue part_queue(w.part_pair_cost_prefix, omp_get_max_threads());
#pragma omp parallel if (nq >= kMinParallelItems)
  {
    const int thread = omp_get_thread_num();
    for (int first = 0, last = 0; part_queue.next(thread, first, last);) {
      for (int k = first; k < last; ++k) {
        PartPair& pair = part_pairs[static_cast<size_t>(k)];
        const ContactGeometry& g = w.part_contact[static_cast<size_t>(k)];
        PairLoad& load = w.part_force[static_cast<size_t>(k)];
        w.part_touching[static_cast<size_t>(k)] = g.touching ? 1 : 0;
        if (!g.touching) {
          reset_history(pair.history);
          continue;  // its force slot is not read: accumulate_forces skips pairs not touching
        }
        const size_t a = static_cast<size_t>(pair.particle);
        const BodyState& body = state.bodies[static_cast<size_t>(pair.body)];
        const Vec3& point = g.plane_point_m;
        const int material = model.bodies[static_cast<size_t>(pair.body)].parts[static_cast<size_t>(pair.part)].material;
        // a kinematic body is infinitely heavy: the particle's mass and inertia alone
        const PairMotion motion{p.velocity_m_s[a] + w.angular_velocity_rad_s[a].cross(point - p.position_m[a]),
                                body.velocity_m_s + body.angular_velocity_rad_s.cross(point - body.pose.position_m),
                                w.angular_velocity_rad_s[a],
                                body.angular_velocity_rad_s,
                                contact_body(p, a, point),
                                ContactBody{},  // kinematic: infinitely heavy
                                p.inertia_kg_m2[a].minCoeff(),
                                p.size_m[a]};
        const ContactForce f = pair_force(model.parameters(kParticleMaterial, material),
                                          mu[static_cast<size_t>(material)], g, motion, model.dt_s, pair.history);
        load = pair_load(f, point, p.position_m[a], body.pose.position_m);
      }
    }
  }
}

void accumulate_forces(const Model&, State& state) {
  Workspace& w = state.work;
  Particles& p = state.particles;
  const int n = static_cast<int>(p.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    for (int e = w.adjacency_begin[k]; e < w.adjacency_begin[k + 1]; ++e) {
      const int slot = w.adjacency[static_cast<size_t>(e)];
      const size_t pair = static_cast<size_t>(slot / 2);
      if (w.particle_touching[pair] == 0) continue;
      const PairLoad& load = w.particle_force[pair];
      if (slot % 2 == 1) {
        force += load.force_on_b_N;
        torque += load.torque_on_b_N_m;
      } else {
        force += -load.force_on_b_N;
        torque += load.torque_on_a_N_m;
      }
    }
    for (int e = w.part_adjacency_begin[k]; e < w.part_adjacency_begin[k + 1]; ++e) {
      const size_t pair = static_cast<size_t>(w.part_adjacency[static_cast<size_t>(e)]);
      if (w.part_touching[pair] == 0) continue;
      force += -w.part_force[pair].force_on_b_N;
      torque += w.part_force[pair].torque_on_a_N_m;
    }
    p.force_N[k] = force;
    p.torque_N_m[k] = torque;
  }
  for (size_t b = 0; b < state.bodies.size(); ++b) {
    BodyState& body = state.bodies[b];
    std::fill(body.part_force_N.begin(), body.part_force_N.end(), Vec3::Zero());
    std::fill(body.part_torque_N_m.begin(), body.part_torque_N_m.end(), Vec3::Zero());
  }
  const auto& part_pairs = state.neighbours.part_pairs;
  for (size_t k = 0; k < part_pairs.size(); ++k) {
    if (w.part_touching[k] == 0) continue;
    BodyState& body = state.bodies[static_cast<size_t>(part_pairs[k].body)];
    body.part_force_N[static_cast<size_t>(part_pairs[k].part)] += w.part_force[k].force_on_b_N;
    body.part_torque_N_m[static_cast<size_t>(part_pairs[k].part)] += w.part_force[k].torque_on_b_N_m;
  }
  for (BodyState& body : state.bodies) {
    body.force_N.setZero();
    body.torque_N_m.setZero();
    for (size_t q = 0; q < body.part_force_N.size(); ++q) {
      body.force_N += body.part_force_N[q];
      body.torque_N_m += body.part_torque_N_m[q];
    }
  }
}

SteadyFaceCount count_steady_faces(const State& state) {
  const Workspace& w = state.work;
  const auto& pairs = state.neighbours.particle_pairs;
  const auto& part_pairs = state.neighbours.part_pairs;
  std::int64_t touching = 0;
  // each thread counts the pairs of its own block (as the step gives them out): a
  // serial count draws every pair into one core's cache and makes the next step, on 2
  // threads, 6 % slower
  const bool blocks =
      w.pair_cost_prefix.size() == pairs.size() + 1 && w.part_pair_cost_prefix.size() == part_pairs.size() + 1;
#pragma omp parallel reduction(+ : touching) if (blocks && pairs.size() >= kMinParallelItems)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    const auto [first, last] = blocks ? weighted_block(w.pair_cost_prefix, t, threads)
                                      : std::pair<int, int>{0, static_cast<int>(pairs.size())};
    const size_t end = std::min(static_cast<size_t>(last), w.particle_contact.size());
    for (size_t k = static_cast<size_t>(first); k < end; ++k) touching += w.particle_contact[k].touching ? 1 : 0;
    const auto [part_first, part_last] = blocks ? weighted_block(w.part_pair_cost_prefix, t, threads)
                                                : std::pair<int, int>{0, static_cast<int>(part_pairs.size())};
    const size_t part_end = std::min(static_cast<size_t>(part_last), w.part_contact.size());
    for (size_t k = static_cast<size_t>(part_first); k < part_end; ++k) touching += w.part_contact[k].touching ? 1 : 0;
  }
  SteadyFaceCount c;
  c.touching = static_cast<decltype(c.touching)>(touching);
  c.steady = static_cast<decltype(c.steady)>(w.steady_faces_used);
  return c;
}

}  // namespace dem
