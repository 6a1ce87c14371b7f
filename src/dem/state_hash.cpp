#include "dem/state_hash.h"

#include <cstring>

namespace dem {
namespace {

// FNV-1a over the raw bytes: any bit that differs changes the hash
struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void bytes(const void* data, size_t n) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 0x100000001b3ULL;
  }
  void vec(const Vec3& v) { bytes(v.data(), 3 * sizeof(double)); }
};

}  // namespace

std::uint64_t text_hash(std::string_view text) {
  Fnv f;
  f.bytes(text.data(), text.size());
  return f.h;
}

std::uint64_t state_hash(const State& state) {
  Fnv f;
  f.bytes(&state.time_s, sizeof state.time_s);
  const Particles& p = state.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    f.vec(p.position_m[i]);
    f.vec(p.velocity_m_s[i]);
    f.vec(p.angular_momentum_kg_m2_s[i]);
    f.bytes(p.orientation[i].coeffs().data(), 4 * sizeof(double));
  }
  for (const ParticlePair& q : state.neighbours.particle_pairs) f.vec(q.history.shear_force_N);
  for (const PartPair& q : state.neighbours.part_pairs) f.vec(q.history.shear_force_N);
  for (const BodyState& b : state.bodies) f.vec(b.force_N);
  return f.h;
}

}  // namespace dem
