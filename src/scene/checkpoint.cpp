#include "scene/checkpoint.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "scene/atomic_file.h"
#include "scene/binary_io.h"
#include "scene/input_error.h"

namespace scene {
namespace {

constexpr char kMagic[8] = {'B', 'K', 'D', 'M', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kVersion = 3;  // 2: the caller's extra bytes at the end; 3: rolling torque history

using Writer = BinaryWriter;
using Reader = BinaryReader;

// A PartPair has padding after `part` (its PlaneCache is 8-aligned); written raw it
// would carry whatever bytes the pair was built with, so two equal states could give
// different files. Each pair is written from a copy with zeroed padding.
void part_pairs_io(Writer& w, const std::vector<dem::PartPair>& pairs) {
  w.pod(static_cast<std::uint64_t>(pairs.size()));
  for (const dem::PartPair& p : pairs) {
    dem::PartPair c;
    std::memset(static_cast<void*>(&c), 0, sizeof c);
    c.particle = p.particle;
    c.body = p.body;
    c.part = p.part;
    c.plane = p.plane;
    c.history = p.history;
    w.pod(c);
  }
}
void part_pairs_io(Reader& r, std::vector<dem::PartPair>& pairs) { r.vec(pairs); }

template <class IO, class S>
void fields(IO& io, S& s) {
  io.pod(s.time_s);
  io.pod(s.step);
  auto& p = s.particles;
  io.vec(p.shape);
  io.vec(p.size_m);
  io.vec(p.mass_kg);
  io.vec(p.inertia_kg_m2);
  io.vec(p.position_m);
  io.vec(p.orientation);
  io.vec(p.velocity_m_s);
  io.vec(p.angular_momentum_kg_m2_s);
  io.vec(p.force_N);
  io.vec(p.torque_N_m);
  auto& nl = s.neighbours;
  io.vec(nl.particle_pairs);
  part_pairs_io(io, nl.part_pairs);
  io.vec(nl.reference_position_m);
  io.vec(nl.reference_body_pose);
  io.vec(nl.reference_body_active);
  io.pod(nl.valid);
  io.pod(nl.builds);
}

template <class IO, class B>
void body_fields(IO& io, B& b) {
  io.pod(b.pose);
  io.pod(b.velocity_m_s);
  io.pod(b.angular_velocity_rad_s);
  io.pod(b.active);
  io.pod(b.force_N);
  io.pod(b.torque_N_m);
  io.vec(b.part_force_N);
  io.vec(b.part_torque_N_m);
}

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open checkpoint");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Reader open_checked(const std::string& bytes, const std::filesystem::path& file, std::uint64_t& hash) {
  Reader r{bytes, 0, file.string()};
  char magic[8];
  for (char& c : magic) r.pod(c);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw InputError(file.string() + ": not a bucketdem checkpoint");
  std::uint32_t version = 0;
  r.pod(version);
  if (version != kVersion)
    throw InputError(file.string() + ": checkpoint format " + std::to_string(version) + ", this build reads " +
                     std::to_string(kVersion));
  r.pod(hash);
  return r;
}

}  // namespace

void save_checkpoint(const std::filesystem::path& file, const dem::State& state, std::uint64_t model_hash,
                     const std::string& extra) {
  Writer w;
  for (char c : kMagic) w.pod(c);
  w.pod(kVersion);
  w.pod(model_hash);
  fields(w, state);
  w.pod(static_cast<std::uint64_t>(state.bodies.size()));
  for (const dem::BodyState& b : state.bodies) body_fields(w, b);
  w.text(extra);
  write_file_atomically(file, w.out);
}

dem::State load_checkpoint(const std::filesystem::path& file, std::uint64_t expected_model_hash, std::string* extra) {
  const std::string bytes = read_all(file);
  std::uint64_t hash = 0;
  Reader r = open_checked(bytes, file, hash);
  if (hash != expected_model_hash)
    throw InputError(file.string() + ": checkpoint was made for a different model (hash mismatch)");
  dem::State s;
  fields(r, s);
  std::uint64_t bodies = 0;
  r.pod(bodies);
  if (bodies > 1000) throw InputError(file.string() + ": checkpoint is corrupt");
  s.bodies.resize(bodies);
  for (dem::BodyState& b : s.bodies) body_fields(r, b);
  std::string stored;
  r.text(stored);
  if (extra) *extra = std::move(stored);
  if (r.at != bytes.size()) throw InputError(file.string() + ": checkpoint has trailing bytes");
  return s;
}

std::uint64_t checkpoint_model_hash(const std::filesystem::path& file) {
  const std::string bytes = read_all(file);
  std::uint64_t hash = 0;
  open_checked(bytes, file, hash);
  return hash;
}

}  // namespace scene
