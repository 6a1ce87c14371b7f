#include "dem/particles.h"

#include <cmath>
#include <stdexcept>

namespace dem {

int add_particle(const Model& model, State& state, int shape, double size_m, const Pose& pose,
                 const Vec3& velocity_m_s) {
  if (shape < 0 || shape >= static_cast<int>(model.shapes.size()))
    throw std::out_of_range("add_particle: no prototype " + std::to_string(shape));
  if (!(size_m > 0.0)) throw std::invalid_argument("add_particle: size must be > 0 m");
  Particles& p = state.particles;
  const double rho = model.particle_density_kg_m3;
  p.shape.push_back(shape);
  p.size_m.push_back(size_m);
  p.mass_kg.push_back(rho * size_m * size_m * size_m);
  p.inertia_kg_m2.push_back(rho * std::pow(size_m, 5) * model.shapes[static_cast<size_t>(shape)].inertia_per_density_m5);
  p.position_m.push_back(pose.position_m);
  p.orientation.push_back(pose.orientation.normalized());
  p.velocity_m_s.push_back(velocity_m_s);
  p.angular_momentum_kg_m2_s.push_back(Vec3::Zero());
  p.force_N.push_back(Vec3::Zero());
  p.torque_N_m.push_back(Vec3::Zero());
  state.work.clearance_builds = -1;  // the workspace's per-pair records are of the old lists
  state.neighbours.valid = false;
  return static_cast<int>(p.size() - 1);
}

namespace {

template <class T>
void compact(std::vector<T>& v, const std::vector<int>& new_index) {
  size_t out = 0;
  for (size_t i = 0; i < v.size(); ++i)
    if (new_index[i] >= 0) v[out++] = v[i];
  v.resize(out);
}

}  // namespace

size_t remove_particles(State& state, const std::function<bool(int)>& remove) {
  Particles& p = state.particles;
  std::vector<int> new_index(p.size(), -1);
  int kept = 0;
  for (size_t i = 0; i < p.size(); ++i)
    if (!remove(static_cast<int>(i))) new_index[i] = kept++;
  const size_t removed = p.size() - static_cast<size_t>(kept);
  if (removed == 0) return 0;
  p.for_each_array([&](auto& v) { compact(v, new_index); });

  // renumber the pairs that survive; order by (a, b) is preserved by a monotone map
  NeighbourLists& nl = state.neighbours;
  std::vector<ParticlePair> pairs;
  for (ParticlePair q : nl.particle_pairs) {
    if (new_index[q.a] < 0 || new_index[q.b] < 0) continue;
    q.a = new_index[q.a];
    q.b = new_index[q.b];
    pairs.push_back(q);
  }
  nl.particle_pairs = std::move(pairs);
  std::vector<PartPair> part_pairs;
  for (PartPair q : nl.part_pairs) {
    if (new_index[q.particle] < 0) continue;
    q.particle = new_index[q.particle];
    part_pairs.push_back(q);
  }
  nl.part_pairs = std::move(part_pairs);
  nl.valid = false;  // history is kept; the lists are rebuilt (and the history carried) next step
  state.work.clearance_builds = -1;  // the workspace's per-pair records are of the old numbering
  return removed;
}

void init_bodies(const Model& model, State& state) {
  state.bodies.assign(model.bodies.size(), BodyState{});
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    state.bodies[b].part_force_N.assign(model.bodies[b].parts.size(), Vec3::Zero());
    state.bodies[b].part_torque_N_m.assign(model.bodies[b].parts.size(), Vec3::Zero());
  }
  state.neighbours.valid = false;
}

}  // namespace dem
