#include "dem/neighbour_search.h"

#include <omp.h>

#include "dem/particle_order.h"
#include "dem/step.h"
#include "dem/separation_bound.h"
#include "dem/parallel.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace dem {
namespace {

// largest distance any point of body b can have moved since the last build (m)
double body_displacement_m(const Model& model, const State& state, size_t b) {
  const Pose& now = state.bodies[b].pose;
  const Pose& then = state.neighbours.reference_body_pose[b];
  double reach = 0.0;
  for (const KinematicPart& part : model.bodies[b].parts)
    for (const Vec3& v : part.shape.vertices()) reach = std::max(reach, v.norm());
  const double angle = now.orientation.angularDistance(then.orientation);
  return (now.position_m - then.position_m).norm() + angle * reach;
}

bool stale(const Model& model, const State& state) {
  const NeighbourLists& nl = state.neighbours;
  if (!nl.valid || nl.reference_position_m.size() != state.particles.size() ||
      nl.reference_body_pose.size() != state.bodies.size() || nl.reference_body_active.size() != state.bodies.size())
    return true;
  for (size_t b = 0; b < state.bodies.size(); ++b)
    if (static_cast<bool>(nl.reference_body_active[b]) != state.bodies[b].active) return true;
  // A pair left out at the build was more than the skin apart (bounding spheres about
  // the centres, so turning does not count): it can touch only once the two particles'
  // displacements add up to more than the skin, and no two add up to more than the two
  // largest. (Twice the largest, the textbook test, rebuilds all lists whenever one
  // grain flies: in a dig of coarse grains that was every second step.)
  double first2 = 0.0, second2 = 0.0;  // the two largest squared displacements (m^2)
  const auto& x = state.particles.position_m;
  // (serial: a parallel region at every step costs more than this loop saves)
  for (size_t i = 0; i < x.size(); ++i) {
    const double d2 = (x[i] - nl.reference_position_m[i]).squaredNorm();
    if (d2 > second2) {
      second2 = std::min(d2, first2);
      first2 = std::max(d2, first2);
    }
  }
  const double max_particle = std::sqrt(first2);
  if (max_particle + std::sqrt(second2) > model.skin_m) return true;
  for (size_t b = 0; b < state.bodies.size(); ++b)
    if (max_particle + body_displacement_m(model, state, b) > model.skin_m) return true;
  return false;
}

struct Grid {
  Vec3 origin;
  double cell_m;
  int nx, ny, nz;
  std::vector<int> cell_begin;  // counting sort of particles by cell
  std::vector<int> sorted;

  int cell_of(const Vec3& p, int& ix, int& iy, int& iz) const {
    ix = std::clamp(static_cast<int>((p.x() - origin.x()) / cell_m), 0, nx - 1);
    iy = std::clamp(static_cast<int>((p.y() - origin.y()) / cell_m), 0, ny - 1);
    iz = std::clamp(static_cast<int>((p.z() - origin.z()) / cell_m), 0, nz - 1);
    return (iz * ny + iy) * nx + ix;
  }
};

Grid build_grid(const std::vector<Vec3>& x, double cell_m) {
  Grid g;
  Vec3 lo = x[0], hi = x[0];
  for (const Vec3& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // keep the cell count proportional to the particle count even if one particle strays
  const double max_cells = 8.0 * static_cast<double>(x.size()) + 64.0;
  const Vec3 extent = hi - lo;
  while ((std::floor(extent.x() / cell_m) + 1) * (std::floor(extent.y() / cell_m) + 1) *
             (std::floor(extent.z() / cell_m) + 1) > max_cells)
    cell_m *= 1.5;
  g.origin = lo;
  g.cell_m = cell_m;
  g.nx = static_cast<int>(extent.x() / cell_m) + 1;
  g.ny = static_cast<int>(extent.y() / cell_m) + 1;
  g.nz = static_cast<int>(extent.z() / cell_m) + 1;
  const size_t cells = static_cast<size_t>(g.nx) * g.ny * g.nz;
  std::vector<int> cell(x.size());
  g.cell_begin.assign(cells + 1, 0);
  for (size_t i = 0; i < x.size(); ++i) {
    int ix, iy, iz;
    cell[i] = g.cell_of(x[i], ix, iy, iz);
    ++g.cell_begin[static_cast<size_t>(cell[i]) + 1];
  }
  for (size_t c = 0; c < cells; ++c) g.cell_begin[c + 1] += g.cell_begin[c];
  std::vector<int> fill(g.cell_begin.begin(), g.cell_begin.end() - 1);
  g.sorted.resize(x.size());
  for (size_t i = 0; i < x.size(); ++i) g.sorted[static_cast<size_t>(fill[static_cast<size_t>(cell[i])]++)] = static_cast<int>(i);
  return g;
}

// particle-particle candidates of particle i with j > i, appended in increasing j
template <class Visit>
void for_each_candidate(const Grid& g, const std::vector<Vec3>& x, const std::vector<double>& radius,
                        double skin_m, int i, Visit&& visit) {
  int ix, iy, iz;
  g.cell_of(x[static_cast<size_t>(i)], ix, iy, iz);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = ix + dx, cy = iy + dy, cz = iz + dz;
        if (cx < 0 || cy < 0 || cz < 0 || cx >= g.nx || cy >= g.ny || cz >= g.nz) continue;
        const size_t c = static_cast<size_t>((cz * g.ny + cy) * g.nx + cx);
        for (int k = g.cell_begin[c]; k < g.cell_begin[c + 1]; ++k) {
          const int j = g.sorted[static_cast<size_t>(k)];
          if (j <= i) continue;
          const double reach = radius[static_cast<size_t>(i)] + radius[static_cast<size_t>(j)] + skin_m;
          if ((x[static_cast<size_t>(i)] - x[static_cast<size_t>(j)]).squaredNorm() < reach * reach) visit(j);
        }
      }
}

// from[k]: the index in the old list of new pair k, -1 for a new pair
void build_particle_pairs(const Model& model, State& state, const std::vector<double>& radius,
                          std::vector<int>& from) {
  const auto& x = state.particles.position_m;
  const int n = static_cast<int>(x.size());
  const auto& old = state.neighbours.particle_pairs;
  std::vector<ParticlePair> fresh;
  if (n > 1) {
    double max_radius = 0.0;
    for (double r : radius) max_radius = std::max(max_radius, r);
    const Grid grid = build_grid(x, 2.0 * max_radius + model.skin_m);
    // Each thread lists the candidates (a, b) of one contiguous block of particles
    // (schedule(static) gives the blocks out in thread order), so the blocks joined in
    // thread order are the list sorted by (a, b), whatever the thread count; then each
    // thread writes its block's pairs into the list, with what the surviving pairs
    // remember (both lists sorted by (a, b): a merge from where its first pair would be
    // in the old list). The pairs are 120 bytes, their candidates 8: the list is written
    // once, by both threads (it was built per thread and joined, then merged, on one
    // thread: 30 ms a rebuild on the bench's 17 000 particles, on 1 thread or 2).
    std::vector<std::vector<std::pair<int, int>>> blocks;
    std::vector<size_t> offset;
#pragma omp parallel if (n >= kMinParallelItems)
    {
#pragma omp single
      {
        blocks.resize(static_cast<size_t>(omp_get_num_threads()));
        offset.assign(blocks.size() + 1, 0);
      }
      const size_t t = static_cast<size_t>(omp_get_thread_num());
      std::vector<std::pair<int, int>>& mine = blocks[t];
      // room for 8 candidates per particle (the bench's bed has 4.5, a pile about 11)
      mine.reserve(8 * static_cast<size_t>(n) / blocks.size());
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) {
        const size_t first = mine.size();
        for_each_candidate(grid, x, radius, model.skin_m, i, [&](int j) { mine.emplace_back(i, j); });
        std::sort(mine.begin() + static_cast<std::ptrdiff_t>(first), mine.end());
      }
#pragma omp single
      {
        for (size_t b = 0; b < blocks.size(); ++b) offset[b + 1] = offset[b] + blocks[b].size();
        fresh.resize(offset.back());
        from.assign(fresh.size(), -1);
      }
      const size_t base = offset[t];
      size_t k = static_cast<size_t>(
          std::lower_bound(old.begin(), old.end(), mine.empty() ? std::pair(n, n) : mine.front(),
                           [](const ParticlePair& p, const std::pair<int, int>& c) { return std::pair(p.a, p.b) < c; }) -
          old.begin());
      for (size_t m = 0; m < mine.size(); ++m) {
        ParticlePair& p = fresh[base + m];
        p.a = mine[m].first;
        p.b = mine[m].second;
        while (k < old.size() && (old[k].a < p.a || (old[k].a == p.a && old[k].b < p.b))) ++k;
        if (k < old.size() && old[k].a == p.a && old[k].b == p.b) {
          p.plane = old[k].plane;
          p.history = old[k].history;
          from[base + m] = static_cast<int>(k);
        }
      }
    }
  }
  if (n <= 1) from.clear();
  state.neighbours.particle_pairs = std::move(fresh);
}

void build_part_pairs(const Model& model, State& state, const std::vector<double>& radius, std::vector<int>& from) {
  const auto& x = state.particles.position_m;
  std::vector<PartPair> fresh;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    if (!state.bodies[b].active) continue;
    const Pose& pose = state.bodies[b].pose;
    const Mat3 R = pose.orientation.toRotationMatrix();
    for (size_t q = 0; q < model.bodies[b].parts.size(); ++q) {
      const ConvexPolyhedron& shape = model.bodies[b].parts[q].shape;
      std::vector<Vec3> normal(shape.face_normals().size());
      std::vector<double> offset(normal.size());
      for (size_t f = 0; f < normal.size(); ++f) {
        normal[f] = R * shape.face_normals()[f];
        offset[f] = shape.face_offsets()[f] + normal[f].dot(pose.position_m);
      }
      // a sphere is clear of a convex part if it lies beyond one face plane
      const int n = static_cast<int>(x.size());
      std::vector<char> near(x.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
      for (int i = 0; i < n; ++i) {
        const size_t k = static_cast<size_t>(i);
        const double reach = radius[k] + model.skin_m;
        bool clear = false;
        for (size_t f = 0; f < normal.size() && !clear; ++f) clear = normal[f].dot(x[k]) - offset[f] > reach;
        near[k] = clear ? 0 : 1;
      }
      for (size_t i = 0; i < x.size(); ++i)
        if (near[i]) fresh.push_back(PartPair{static_cast<int>(i), static_cast<int>(b), static_cast<int>(q), {}, {}});
    }
  }
  const auto& old = state.neighbours.part_pairs;
  auto key = [](const PartPair& p) { return std::tuple(p.body, p.part, p.particle); };
  from.assign(fresh.size(), -1);
  size_t k = 0;
  for (size_t q = 0; q < fresh.size(); ++q) {
    PartPair& p = fresh[q];
    while (k < old.size() && key(old[k]) < key(p)) ++k;
    if (k < old.size() && key(old[k]) == key(p)) {
      p.plane = old[k].plane;
      p.history = old[k].history;
      from[q] = static_cast<int>(k);
    }
  }
  state.neighbours.part_pairs = std::move(fresh);
}

// The workspace's per-pair records (separation_bound.h, steady_face.h) of the pairs
// that survive a rebuild go with them, so that a rebuild does not undo the skips:
// they depend on the pair and the odometers only, not on the list. v is kept
// only if it belongs to the old list (old_size entries); new pairs get `fresh`.
template <class T>
void carry(std::vector<T>& v, const std::vector<int>& from, size_t old_size, bool valid, const T& fresh) {
  std::vector<T> out(from.size(), fresh);
  const int n = static_cast<int>(from.size());
  if (valid && v.size() == old_size) {
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
    for (int k = 0; k < n; ++k)
      if (from[static_cast<size_t>(k)] >= 0) out[static_cast<size_t>(k)] = v[static_cast<size_t>(from[static_cast<size_t>(k)])];
  }
  v = std::move(out);
}

// for each particle its pair slots in increasing pair order: fixed summation order
void build_adjacency(size_t n, const std::vector<ParticlePair>& pairs, const std::vector<PartPair>& part_pairs,
                     Workspace& w) {
  w.adjacency_begin.assign(n + 1, 0);
  for (const ParticlePair& p : pairs) {
    ++w.adjacency_begin[static_cast<size_t>(p.a) + 1];
    ++w.adjacency_begin[static_cast<size_t>(p.b) + 1];
  }
  for (size_t i = 0; i < n; ++i) w.adjacency_begin[i + 1] += w.adjacency_begin[i];
  w.adjacency.resize(2 * pairs.size());
  std::vector<int> fill(w.adjacency_begin.begin(), w.adjacency_begin.end() - 1);
  for (size_t k = 0; k < pairs.size(); ++k) {
    w.adjacency[static_cast<size_t>(fill[static_cast<size_t>(pairs[k].a)]++)] = static_cast<int>(2 * k);
    w.adjacency[static_cast<size_t>(fill[static_cast<size_t>(pairs[k].b)]++)] = static_cast<int>(2 * k + 1);
  }
  w.part_adjacency_begin.assign(n + 1, 0);
  for (const PartPair& p : part_pairs) ++w.part_adjacency_begin[static_cast<size_t>(p.particle) + 1];
  for (size_t i = 0; i < n; ++i) w.part_adjacency_begin[i + 1] += w.part_adjacency_begin[i];
  w.part_adjacency.resize(part_pairs.size());
  fill.assign(w.part_adjacency_begin.begin(), w.part_adjacency_begin.end() - 1);
  for (size_t k = 0; k < part_pairs.size(); ++k)
    w.part_adjacency[static_cast<size_t>(fill[static_cast<size_t>(part_pairs[k].particle)]++)] = static_cast<int>(k);
}

}  // namespace

bool update_neighbour_lists(const Model& model, State& state) {
  if (!stale(model, state)) {
    // after loading a checkpoint the lists are valid but the derived adjacency is not yet built
    Workspace& w = state.work;
    if (w.adjacency_begin.size() != state.particles.size() + 1 ||
        w.adjacency.size() != 2 * state.neighbours.particle_pairs.size() ||
        w.part_adjacency.size() != state.neighbours.part_pairs.size())
      build_adjacency(state.particles.size(), state.neighbours.particle_pairs, state.neighbours.part_pairs, w);
    return false;
  }
  check_particles_in_domain(model, state);
  // neighbours in space become neighbours in memory (particle_order.h); a small
  // set fits in the cache whatever its order, and keeps its indices
  if (state.particles.size() >= kMinSortedParticles) sort_particles_along_curve(model, state);
  const size_t n = state.particles.size();
  std::vector<double> radius(n);
  for (size_t i = 0; i < n; ++i) radius[i] = particle_radius_m(model, state, i);
  // the workspace's records belong to the lists being replaced (not, e.g., to a checkpoint's)
  Workspace& w = state.work;
  const bool records_valid = w.clearance_builds == state.neighbours.builds;
  const size_t old_pairs = state.neighbours.particle_pairs.size(), old_parts = state.neighbours.part_pairs.size();
  std::vector<int> from_pairs, from_parts;
  build_particle_pairs(model, state, radius, from_pairs);
  build_part_pairs(model, state, radius, from_parts);
  build_adjacency(n, state.neighbours.particle_pairs, state.neighbours.part_pairs, w);
  carry(w.pair_clear_until, from_pairs, old_pairs, records_valid, kNoClearance);
  carry(w.particle_contact, from_pairs, old_pairs, records_valid, ContactGeometry{});
  carry(w.pair_steady, from_pairs, old_pairs, records_valid, SteadyRecord{});
  carry(w.part_pair_steady, from_parts, old_parts, records_valid, SteadyRecord{});
  // a skipped particle-part pair keeps its last result: both go with it
  carry(w.part_pair_clear_until, from_parts, old_parts, records_valid, kNoClearance);
  carry(w.part_contact, from_parts, old_parts, records_valid, ContactGeometry{});
  NeighbourLists& nl = state.neighbours;
  nl.reference_position_m = state.particles.position_m;
  nl.reference_body_pose.clear();
  nl.reference_body_active.clear();
  for (const BodyState& b : state.bodies) {
    nl.reference_body_pose.push_back(b.pose);
    nl.reference_body_active.push_back(b.active ? 1 : 0);
  }
  nl.valid = true;
  ++nl.builds;
  w.clearance_builds = nl.builds;
  return true;
}

}  // namespace dem
