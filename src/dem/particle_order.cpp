#include "dem/particle_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

#include "dem/neighbour_search.h"
#include "dem/separation_bound.h"
#include "dem/steady_face.h"

namespace dem {
namespace {

// the low 21 bits of x spread to every third bit
std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// out[k] = v[order[k]]; v is left alone unless it has one entry per item
template <class T>
void permute(std::vector<T>& v, const std::vector<int>& order) {
  if (v.size() != order.size()) return;
  std::vector<T> out(v.size());
  for (size_t k = 0; k < order.size(); ++k) out[k] = v[static_cast<size_t>(order[k])];
  v = std::move(out);
}

// the same contact seen from the other body
void mirror(ParticlePair& p) {
  std::swap(p.a, p.b);
  p.plane.normal = -p.plane.normal;
  for (int k = 0; k < 3; ++k) std::swap(p.plane.link_a[k], p.plane.link_b[k]);
  // the shear force and the rolling couple act on B; the twist is about the normal, on B,
  // so it keeps its sign (both the torque and the normal turn round)
  // (0 - x, not -x: a cleared history stays +0, bit for bit)
  p.history.shear_force_N = Vec3::Zero() - p.history.shear_force_N;
  p.history.last_normal = Vec3::Zero() - p.history.last_normal;
  p.history.rolling_torque_N_m = Vec3::Zero() - p.history.rolling_torque_N_m;
}

// moves each particle's world geometry (count[i] entries from begin[i]) into index order
template <class T>
void regroup(std::vector<T>& data, std::vector<int>& begin, const std::vector<int>& order,
             const std::vector<int>& count_of_old) {
  std::vector<T> out(data.size());
  std::vector<int> fresh(begin.size(), 0);
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t old = static_cast<size_t>(order[k]);
    std::copy_n(data.begin() + begin[old], count_of_old[old], out.begin() + fresh[k]);
    fresh[k + 1] = fresh[k] + count_of_old[old];
  }
  data = std::move(out);
  begin = std::move(fresh);
}

// each particle's place on the curve: the Morton code of its cell
std::vector<std::uint64_t> curve_keys(const Model& model, const State& state) {
  const auto& x = state.particles.position_m;
  const size_t n = x.size();
  double cell_m = 0.0;
  for (size_t i = 0; i < n; ++i) cell_m = std::max(cell_m, 2.0 * particle_radius_m(model, state, i));
  std::vector<std::uint64_t> key(n, 0);
  if (!(cell_m > 0.0)) return key;
  // cells counted from a fixed origin (not the particles' lowest corner, which moves
  // and would renumber every cell); 2^21 cells each way, the far ones share the edge cells
  for (size_t i = 0; i < n; ++i) {
    std::uint64_t c[3];
    for (int d = 0; d < 3; ++d) {
      const double q = std::floor(x[i][d] / cell_m) + 1048576.0;
      c[d] = q >= 0.0 ? (q < 2097151.0 ? static_cast<std::uint64_t>(q) : 2097151) : 0;
    }
    key[i] = spread_bits(c[0]) | spread_bits(c[1]) << 1 | spread_bits(c[2]) << 2;
  }
  return key;
}

std::vector<int> order_by(const std::vector<std::uint64_t>& key) {
  std::vector<int> order(key.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return key[static_cast<size_t>(a)] < key[static_cast<size_t>(b)]; });
  return order;
}

}  // namespace

std::vector<int> curve_order(const Model& model, const State& state) { return order_by(curve_keys(model, state)); }

void reorder_particles(State& state, const std::vector<int>& order) {
  const size_t n = state.particles.size();
  std::vector<int> new_index(n);
  for (size_t k = 0; k < n; ++k) new_index[static_cast<size_t>(order[k])] = static_cast<int>(k);
  state.particles.for_each_array([&](auto& v) { permute(v, order); });
  NeighbourLists& nl = state.neighbours;
  Workspace& w = state.work;
  permute(nl.reference_position_m, order);
  // per particle in the workspace
  if (w.vertex_begin.size() == n + 1 && w.face_begin.size() == n + 1) {
    std::vector<int> vertices(n), faces(n);
    for (size_t i = 0; i < n; ++i) {
      vertices[i] = w.vertex_begin[i + 1] - w.vertex_begin[i];
      faces[i] = w.face_begin[i + 1] - w.face_begin[i];
    }
    regroup(w.world_vertices_m, w.vertex_begin, order, vertices);
    std::vector<int> face_begin = w.face_begin;
    regroup(w.world_face_normals, face_begin, order, faces);
    regroup(w.world_face_offsets_m, w.face_begin, order, faces);
  }
  permute(w.angular_velocity_rad_s, order);
  permute(w.travel, order);
  // particle pairs: renamed, mirrored where the ends swap, then sorted by (a, b) again
  auto& pairs = nl.particle_pairs;
  std::vector<char> mirrored(pairs.size(), 0);
  for (size_t k = 0; k < pairs.size(); ++k) {
    ParticlePair& q = pairs[k];
    q.a = new_index[static_cast<size_t>(q.a)];
    q.b = new_index[static_cast<size_t>(q.b)];
    if (q.a > q.b) {
      mirror(q);
      mirrored[k] = 1;
    }
  }
  std::vector<int> by_pair(pairs.size());
  std::iota(by_pair.begin(), by_pair.end(), 0);
  std::sort(by_pair.begin(), by_pair.end(), [&](int i, int j) {
    const ParticlePair &u = pairs[static_cast<size_t>(i)], &v = pairs[static_cast<size_t>(j)];
    return u.a != v.a ? u.a < v.a : u.b < v.b;
  });
  // the skips' records of a mirrored pair describe the other side: test it afresh
  // (its geometry and force are recomputed before they are read)
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!mirrored[k]) continue;
    if (k < w.pair_clear_until.size()) w.pair_clear_until[k] = kNoClearance;
    if (k < w.pair_steady.size()) w.pair_steady[k] = SteadyRecord{};
    if (k < w.particle_contact.size()) w.particle_contact[k] = ContactGeometry{};
  }
  permute(pairs, by_pair);
  permute(w.pair_clear_until, by_pair);
  permute(w.pair_steady, by_pair);
  permute(w.particle_contact, by_pair);
  permute(w.particle_force, by_pair);
  permute(w.particle_touching, by_pair);
  // particle-part pairs: renamed, sorted by (body, part, particle) again
  auto& parts = nl.part_pairs;
  for (PartPair& q : parts) q.particle = new_index[static_cast<size_t>(q.particle)];
  std::vector<int> by_part(parts.size());
  std::iota(by_part.begin(), by_part.end(), 0);
  std::sort(by_part.begin(), by_part.end(), [&](int i, int j) {
    const PartPair &u = parts[static_cast<size_t>(i)], &v = parts[static_cast<size_t>(j)];
    if (u.body != v.body) return u.body < v.body;
    return u.part != v.part ? u.part < v.part : u.particle < v.particle;
  });
  permute(parts, by_part);
  permute(w.part_pair_steady, by_part);
  permute(w.part_pair_clear_until, by_part);
  permute(w.part_contact, by_part);
  permute(w.part_force, by_part);
  permute(w.part_touching, by_part);
  // the force sums' adjacency belongs to the old names: rebuilt by the next list update
  w.adjacency_begin.clear();
  w.adjacency.clear();
  w.part_adjacency_begin.clear();
  w.part_adjacency.clear();
}

bool sort_particles_along_curve(const Model& model, State& state) {
  const std::vector<std::uint64_t> key = curve_keys(model, state);
  // a particle that changed cells breaks the order in at most two places; a few
  // such do not spoil the cache, and re-sorting costs a copy of every pair
  size_t breaks = 0;
  for (size_t k = 0; k + 1 < key.size(); ++k) breaks += key[k] > key[k + 1] ? 1 : 0;
  if (breaks <= key.size() / kSortBreaksPerParticle) return false;
  reorder_particles(state, order_by(key));
  return true;
}

}  // namespace dem
