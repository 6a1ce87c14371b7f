#include "scene/checkpoint.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <type_traits>

#include "scene/atomic_file.h"
#include "scene/binary_io.h"
#include "scene/input_error.h"

namespace scene {
namespace {

constexpr char kMagic[8] = {'B', 'K', 'D', 'M', 'C', 'K', 'P', 'T'};
// 2: the caller's extra bytes at the end; 3: rolling torque history; 4: a CRC-32 of
// everything before it at the end
constexpr std::uint32_t kVersion = 4;
constexpr std::size_t kHeaderBytes = sizeof kMagic + sizeof(std::uint32_t) + sizeof(std::uint64_t);
constexpr std::uint64_t kMaxBodies = 1000;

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

// A Pose has padding after its position (the quaternion is 16-byte aligned): written from a
// copy with zeroed padding, like the pairs
dem::Pose zero_padded(const dem::Pose& p) {
  dem::Pose c;
  std::memset(static_cast<void*>(&c), 0, sizeof c);
  c.position_m = p.position_m;
  c.orientation = p.orientation;
  return c;
}
void pose_io(Writer& w, const dem::Pose& p) { w.pod(zero_padded(p)); }
void pose_io(Reader& r, dem::Pose& p) { r.pod(p); }
void poses_io(Writer& w, const std::vector<dem::Pose>& poses) {
  w.pod(static_cast<std::uint64_t>(poses.size()));
  for (const dem::Pose& p : poses) pose_io(w, p);
}
void poses_io(Reader& r, std::vector<dem::Pose>& poses) { r.vec(poses); }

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
  poses_io(io, nl.reference_body_pose);
  io.vec(nl.reference_body_active);
  io.pod(nl.valid);
  io.pod(nl.builds);
}

template <class IO, class B>
void body_fields(IO& io, B& b) {
  pose_io(io, b.pose);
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

std::uint32_t crc32_of(std::string_view bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  for (std::size_t at = 0; at < bytes.size();) {  // zlib takes at most 4 GiB a call
    const uInt n = static_cast<uInt>(std::min<std::size_t>(bytes.size() - at, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + at), n);
    at += n;
  }
  return static_cast<std::uint32_t>(crc);
}

// drops the trailing CRC-32 from bytes once it matches the bytes before it
void strip_checked_crc(std::string& bytes, const std::filesystem::path& file) {
  if (bytes.size() < kHeaderBytes + sizeof(std::uint32_t)) throw InputError(file.string() + ": file is truncated");
  const std::size_t body_bytes = bytes.size() - sizeof(std::uint32_t);
  std::uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + body_bytes, sizeof stored);
  if (stored != crc32_of(std::string_view(bytes).substr(0, body_bytes)))
    throw InputError(file.string() + ": checkpoint is damaged (its CRC-32 does not match: truncated or overwritten)");
  bytes.resize(body_bytes);
}

// checks the magic and the version; reads the model hash into hash
void read_header(Reader& r, const std::filesystem::path& file, std::uint64_t& hash) {
  char magic[8];
  for (char& c : magic) r.pod(c);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw InputError(file.string() + ": not a bucketdem checkpoint");
  std::uint32_t version = 0;
  r.pod(version);
  if (version != kVersion)
    throw InputError(file.string() + ": checkpoint format " + std::to_string(version) + ", this build reads " +
                     std::to_string(kVersion));
  r.pod(hash);
}

// A bool read from arbitrary bytes may hold neither 0 nor 1, which is undefined
// behaviour once used; its byte is inspected without reading it as a bool.
bool is_bool_byte(const bool& b) {
  unsigned char byte = 0;
  std::memcpy(&byte, &b, 1);
  return byte <= 1;
}

// a pair's plane cache: flags, a link of 0 to 3 vertex pairs, a finite normal
bool plane_cache_readable(const dem::PlaneCache& c) {
  return is_bool_byte(c.valid) && c.link_size >= 0 && c.link_size <= 3 && c.normal.allFinite();
}

// indices and sizes that the engine trusts without checking
void check_consistent(const dem::State& s, const std::filesystem::path& file) {
  const auto& p = s.particles;
  const std::size_t n = p.shape.size();
  const bool sizes = p.size_m.size() == n && p.mass_kg.size() == n && p.inertia_kg_m2.size() == n &&
                     p.position_m.size() == n && p.orientation.size() == n && p.velocity_m_s.size() == n &&
                     p.angular_momentum_kg_m2_s.size() == n && p.force_N.size() == n && p.torque_N_m.size() == n;
  const auto bad = [&](const std::string& what) { throw InputError(file.string() + ": checkpoint is corrupt: " + what); };
  if (!sizes) bad("the particle arrays differ in length");
  if (s.step < 0 || !std::isfinite(s.time_s)) bad("step " + std::to_string(s.step) + " at time " + std::to_string(s.time_s));
  for (const int shape : p.shape)
    if (shape < 0) bad("a negative shape index");
  const int count = static_cast<int>(n);
  for (const dem::ParticlePair& q : s.neighbours.particle_pairs) {
    if (q.a < 0 || q.b <= q.a || q.b >= count) bad("a particle pair names a missing particle");
    if (!plane_cache_readable(q.plane)) bad("a particle pair's plane cache is not readable");
  }
  const int bodies = static_cast<int>(s.bodies.size());
  for (const dem::PartPair& q : s.neighbours.part_pairs) {
    if (q.particle < 0 || q.particle >= count || q.body < 0 || q.body >= bodies || q.part < 0 ||
        static_cast<std::size_t>(q.part) >= s.bodies[static_cast<std::size_t>(q.body)].part_force_N.size())
      bad("a particle-part pair names a missing particle or part");
    if (!plane_cache_readable(q.plane)) bad("a particle-part pair's plane cache is not readable");
  }
  if (!is_bool_byte(s.neighbours.valid)) bad("the neighbour lists' valid flag is neither 0 nor 1");
  for (const dem::BodyState& b : s.bodies)
    if (!is_bool_byte(b.active)) bad("a body's active flag is neither 0 nor 1");
  if (s.neighbours.valid && s.neighbours.reference_position_m.size() != n)
    bad("the neighbour lists' reference positions are not one per particle");
}

}  // namespace

CheckpointModelMismatch::CheckpointModelMismatch(const std::filesystem::path& file)
    : InputError(file.string() + ": checkpoint was made for a different model (hash mismatch)") {}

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
  const std::uint32_t crc = crc32_of(w.out);
  w.pod(crc);
  write_file_atomically(file, w.out);
}

dem::State load_checkpoint(const std::filesystem::path& file, std::uint64_t expected_model_hash, std::string* extra) {
  std::string bytes = read_all(file);
  strip_checked_crc(bytes, file);
  Reader r{bytes, 0, file.string()};
  std::uint64_t hash = 0;
  read_header(r, file, hash);
  if (hash != expected_model_hash) throw CheckpointModelMismatch(file);
  dem::State s;
  fields(r, s);
  std::uint64_t bodies = 0;
  r.pod(bodies);
  if (bodies > kMaxBodies) throw InputError(file.string() + ": checkpoint is corrupt");
  s.bodies.resize(bodies);
  for (dem::BodyState& b : s.bodies) body_fields(r, b);
  std::string stored;
  r.text(stored);
  if (extra) *extra = std::move(stored);
  if (r.at != bytes.size()) throw InputError(file.string() + ": checkpoint has trailing bytes");
  check_consistent(s, file);
  return s;
}

void check_checkpoint_fits_model(const dem::State& s, const dem::Model& model, const std::filesystem::path& file) {
  const auto bad = [&](const std::string& what) {
    throw InputError(file.string() + ": checkpoint does not fit the scene's model: " + what);
  };
  const auto& p = s.particles;
  for (const int shape : p.shape)
    if (static_cast<std::size_t>(shape) >= model.shapes.size()) bad("shape index " + std::to_string(shape));
  for (std::size_t i = 0; i < p.shape.size(); ++i) {
    const bool finite = std::isfinite(p.size_m[i]) && std::isfinite(p.mass_kg[i]) && p.inertia_kg_m2[i].allFinite() &&
                        p.position_m[i].allFinite() && p.orientation[i].coeffs().allFinite() &&
                        p.velocity_m_s[i].allFinite() && p.angular_momentum_kg_m2_s[i].allFinite();
    if (!finite || !(p.size_m[i] > 0.0) || !(p.mass_kg[i] > 0.0) || !(p.inertia_kg_m2[i].minCoeff() > 0.0))
      bad("particle " + std::to_string(i) + " is not finite or has no size, mass or inertia");
    // the neighbour grid spans the particles: one far outside the domain (which the
    // health check stops a run at) would overflow its cell indices
    const bool inside = (p.position_m[i].array() >= model.domain_min_m.array()).all() &&
                        (p.position_m[i].array() <= model.domain_max_m.array()).all();
    if (!inside || !(p.size_m[i] <= (model.domain_max_m - model.domain_min_m).maxCoeff()))
      bad("particle " + std::to_string(i) + " lies outside the scene's domain or is larger than it");
  }
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    const dem::BodyState& body = s.bodies[b];
    if (!body.pose.position_m.allFinite() || !body.pose.orientation.coeffs().allFinite() ||
        !body.velocity_m_s.allFinite() || !body.angular_velocity_rad_s.allFinite())
      bad("body " + std::to_string(b) + " has a non-finite pose or velocity");
  }
  if (s.bodies.size() != model.bodies.size())
    bad(std::to_string(s.bodies.size()) + " bodies for " + std::to_string(model.bodies.size()));
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    const std::size_t parts = model.bodies[b].parts.size();
    if (s.bodies[b].part_force_N.size() != parts || s.bodies[b].part_torque_N_m.size() != parts)
      bad("body " + std::to_string(b) + " has other parts");
  }
  const auto& n = s.neighbours;
  if (n.valid && (n.reference_body_pose.size() != s.bodies.size() || n.reference_body_active.size() != s.bodies.size()))
    bad("the neighbour lists' reference poses are not one per body");
}

std::uint64_t checkpoint_model_hash(const std::filesystem::path& file) {
  const std::string bytes = read_all(file);
  Reader r{bytes, 0, file.string()};
  std::uint64_t hash = 0;
  read_header(r, file, hash);
  return hash;
}

}  // namespace scene
