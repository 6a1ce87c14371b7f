// Contact detection throughput: pairs per second for warm touching, warm
// separated and cold queries, cube-cube and mixed prototype pairs.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "dem/common_plane.h"
#include "dem/minkowski_search.h"
#include "dem/overlap_region.h"

namespace {

using dem::ConvexPolyhedron;
using dem::Vec3;

std::vector<ConvexPolyhedron> prototypes() {
  std::vector<std::vector<Vec3>> lists = {
      {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
      {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
      {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1.6}},
      {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {-0.6, -0.6, 1.2}, {0.6, -0.6, 1.2}, {0.6, 0.6, 1.2},
       {-0.6, 0.6, 1.2}},
      {{0, 0, 0}, {2.4, 0, 0}, {0.5, 1.6, 0}, {2.9, 1.6, 0}, {0.3, 0.2, 1}, {2.7, 0.2, 1}, {0.8, 1.8, 1},
       {3.2, 1.8, 1}},
      {{1.2, 0, 0}, {-1.2, 0, 0}, {0, 0.9, 0}, {0, -0.9, 0}, {0, 0, 0.7}, {0, 0, -0.7}}};
  std::vector<ConvexPolyhedron> out;
  for (const auto& l : lists) out.push_back(dem::to_principal_frame(ConvexPolyhedron::hull(l)).shape);
  return out;
}

struct Body {
  const ConvexPolyhedron* shape;
  dem::Pose pose;
  double scale;
  std::vector<Vec3> world;
  void place() {
    world.clear();
    for (const Vec3& v : shape->vertices()) world.push_back(pose.to_world(scale * v));
  }
  dem::PlacedConvex placed() const { return {shape, pose, scale, world}; }
};

struct Case {
  Body a, b;
  dem::PlaneCache cache;
};


// 256 pairs of 10-20 mm particles; touching ones overlap by 0.1-1 % of d
// (B is moved along the normal of a first query until the gap is right)
std::vector<Case> make_cases(bool cubes_only, bool touching, bool warm) {
  static const std::vector<ConvexPolyhedron> protos = prototypes();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g;
  std::vector<Case> cases;
  while (cases.size() < 256) {
    Case c;
    c.a.shape = &protos[cubes_only ? 0 : rng() % protos.size()];
    c.b.shape = &protos[cubes_only ? 0 : rng() % protos.size()];
    c.a.scale = 0.01 + 0.01 * u(rng);
    c.b.scale = 0.01 + 0.01 * u(rng);
    c.a.pose.orientation = dem::Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
    c.b.pose.orientation = dem::Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
    c.a.pose.position_m = Vec3(u(rng), u(rng), u(rng));
    const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
    c.b.pose.position_m = c.a.pose.position_m + 0.5 * (c.a.scale + c.b.scale) * dir;
    c.a.place();
    c.b.place();
    const double d = std::min(c.a.scale, c.b.scale);
    // separated pairs: 5 % of d apart, beyond the margin
    const double target_gap = touching ? -d * (0.001 + 0.009 * u(rng)) : 0.05 * d;
    for (int it = 0; it < 20; ++it) {  // a few Newton-like corrections along the normal
      dem::PlaneCache tmp;
      const auto r = dem::find_common_plane(c.a.placed(), c.b.placed(), tmp, 0.0);
      c.b.pose.position_m += (target_gap - r.gap_m) * r.normal;
      c.b.place();
    }
    dem::PlaneCache tmp;
    const auto r = dem::find_common_plane(c.a.placed(), c.b.placed(), tmp, 0.0);
    if (std::abs(r.gap_m - target_gap) > 1e-3 * d) continue;
    if (warm) {  // a second query at the same pose: the steady state of a lasting contact
      c.cache = tmp;
      dem::find_common_plane(c.a.placed(), c.b.placed(), c.cache, 0.0);
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

void run(benchmark::State& state, bool cubes_only, bool touching, bool warm) {
  std::vector<Case> cases = make_cases(cubes_only, touching, warm);
  // margin: 1 % of a 10 mm particle, a neighbour-list skin
  const double margin_m = 1e-4;
  size_t i = 0;
  long iterations = 0;
  for (auto _ : state) {
    Case& c = cases[i];
    dem::PlaneCache cold;
    const auto r = dem::find_common_plane(c.a.placed(), c.b.placed(), warm ? c.cache : cold, margin_m);
    benchmark::DoNotOptimize(r);
    iterations += r.iterations;
    i = (i + 1) % cases.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["iters/pair"] = static_cast<double>(iterations) / static_cast<double>(state.iterations());
}

// the stages alone, on touching cube pairs
void BM_CubeMinkowskiSearchOnly(benchmark::State& state) {
  std::vector<Case> cases = make_cases(true, true, true);
  size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i];
    benchmark::DoNotOptimize(dem::max_gap_over_minkowski_faces(c.a.placed(), c.b.placed()));
    i = (i + 1) % cases.size();
  }
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_CubeOverlapCentroidOnly(benchmark::State& state) {
  std::vector<Case> cases = make_cases(true, true, true);
  size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i];
    const Vec3& n = c.cache.normal;
    double top = -1e9, bottom = 1e9;
    for (const Vec3& v : c.a.world) top = std::max(top, v.dot(n));
    for (const Vec3& v : c.b.world) bottom = std::min(bottom, v.dot(n));
    dem::OverlapIntegrals p;
    const dem::WorldFaces fa(c.a.placed()), fb(c.b.placed());
    benchmark::DoNotOptimize(dem::overlap_integrals(c.a.placed(), fa, c.b.placed(), fb, n, top, bottom, 1e-12, p));
    benchmark::DoNotOptimize(p);
    i = (i + 1) % cases.size();
  }
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CubeMinkowskiSearchOnly);
BENCHMARK(BM_CubeOverlapCentroidOnly);

void BM_CubeWarmTouching(benchmark::State& s) { run(s, true, true, true); }
void BM_CubeWarmSeparated(benchmark::State& s) { run(s, true, false, true); }
void BM_CubeColdTouching(benchmark::State& s) { run(s, true, true, false); }
void BM_CubeColdSeparated(benchmark::State& s) { run(s, true, false, false); }
void BM_MixedWarmTouching(benchmark::State& s) { run(s, false, true, true); }
void BM_MixedWarmSeparated(benchmark::State& s) { run(s, false, false, true); }
void BM_MixedColdTouching(benchmark::State& s) { run(s, false, true, false); }
void BM_MixedColdSeparated(benchmark::State& s) { run(s, false, false, false); }

BENCHMARK(BM_CubeWarmTouching);
BENCHMARK(BM_CubeWarmSeparated);
BENCHMARK(BM_CubeColdTouching);
BENCHMARK(BM_CubeColdSeparated);
BENCHMARK(BM_MixedWarmTouching);
BENCHMARK(BM_MixedWarmSeparated);
BENCHMARK(BM_MixedColdTouching);
BENCHMARK(BM_MixedColdSeparated);

}  // namespace
