#include "scene/checkpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "dem/particles.h"
#include "dem/random.h"
#include "dem/state_hash.h"
#include "dem/step.h"
#include "scene/input_error.h"
#include "scene/prototype_library.h"
#include "heap_fixture.h"
#include "temp_dir.h"

namespace scene {
namespace {

// the shared heap (heap_fixture.h): falling into a corner of the slab, all touching by the end
using test_fixtures::Heap;
using test_fixtures::falling_heap;

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Equal states give equal files, whatever bytes the pairs' padding held (the
// particle-plate pairs have some): files can be compared to compare runs.
TEST(Checkpoint, EqualStatesGiveEqualFiles) {
  static_assert(sizeof(dem::PartPair) > 3 * sizeof(int) + sizeof(dem::PlaneCache) + sizeof(dem::ContactHistory),
                "no padding: this test would prove nothing");
  const scene_test::TempDir dir;
  Heap a = falling_heap();
  for (int i = 0; i < 300; ++i) dem::step(a.model, a.state);
  ASSERT_GT(a.state.neighbours.part_pairs.size(), 0u);
  save_checkpoint(dir.path() / "clean.ckpt", a.state, 42);
  for (dem::PartPair& p : a.state.neighbours.part_pairs) {
    const dem::PartPair keep = p;
    std::memset(static_cast<void*>(&p), 0xAB, sizeof p);
    p.particle = keep.particle;
    p.body = keep.body;
    p.part = keep.part;
    p.plane = keep.plane;
    p.history = keep.history;
  }
  save_checkpoint(dir.path() / "poisoned.ckpt", a.state, 42);
  EXPECT_EQ(bytes_of(dir.path() / "clean.ckpt"), bytes_of(dir.path() / "poisoned.ckpt"));
}

// A Pose has padding after its position (its quaternion is 16-byte aligned): the bodies'
// poses and the lists' reference poses, poisoned there, give the same file
TEST(Checkpoint, EqualStatesGiveEqualFilesWhateverThePosesPaddingHeld) {
  static_assert(sizeof(dem::Pose) > sizeof(dem::Vec3) + sizeof(dem::Quat), "no padding: this test would prove nothing");
  const scene_test::TempDir dir;
  Heap a = falling_heap();
  for (int i = 0; i < 100; ++i) dem::step(a.model, a.state);
  ASSERT_FALSE(a.state.neighbours.reference_body_pose.empty());
  const auto poison = [](dem::Pose& pose, unsigned char byte) {
    const dem::Pose keep = pose;
    std::memset(static_cast<void*>(&pose), byte, sizeof pose);
    pose.position_m = keep.position_m;
    pose.orientation = keep.orientation;
  };
  dem::State b = a.state;
  for (dem::BodyState& body : a.state.bodies) poison(body.pose, 0xAB);
  for (dem::Pose& pose : a.state.neighbours.reference_body_pose) poison(pose, 0xAB);
  for (dem::BodyState& body : b.bodies) poison(body.pose, 0xCD);
  for (dem::Pose& pose : b.neighbours.reference_body_pose) poison(pose, 0xCD);
  save_checkpoint(dir.path() / "ab.ckpt", a.state, 42);
  save_checkpoint(dir.path() / "cd.ckpt", b, 42);
  EXPECT_EQ(bytes_of(dir.path() / "ab.ckpt"), bytes_of(dir.path() / "cd.ckpt"));
}

TEST(Checkpoint, ResumedRunIsBitIdenticalToAnUninterruptedOne) {
  const scene_test::TempDir dir;
  Heap a = falling_heap();
  for (int i = 0; i < 1500; ++i) dem::step(a.model, a.state);
  save_checkpoint(dir.path() / "mid.ckpt", a.state, 42);
  for (int i = 0; i < 1500; ++i) dem::step(a.model, a.state);

  Heap b = falling_heap();
  b.state = load_checkpoint(dir.path() / "mid.ckpt", 42);
  EXPECT_GT(b.state.neighbours.particle_pairs.size(), 0u);
  for (int i = 0; i < 1500; ++i) dem::step(b.model, b.state);
  EXPECT_EQ(dem::state_hash(a.state), dem::state_hash(b.state));
  EXPECT_EQ(a.state.step, b.state.step);

  // and the check can fail: a checkpoint without its contact history does not resume exactly
  Heap c = falling_heap();
  c.state = load_checkpoint(dir.path() / "mid.ckpt", 42);
  for (auto& pair : c.state.neighbours.particle_pairs) pair.history = dem::ContactHistory{};
  for (int i = 0; i < 1500; ++i) dem::step(c.model, c.state);
  EXPECT_NE(dem::state_hash(a.state), dem::state_hash(c.state));
}

TEST(Checkpoint, RefusesOtherModelsAndDamagedFiles) {
  const scene_test::TempDir dir;
  Heap a = falling_heap();
  save_checkpoint(dir.path() / "x.ckpt", a.state, 7);
  EXPECT_EQ(checkpoint_model_hash(dir.path() / "x.ckpt"), 7u);
  EXPECT_THROW(load_checkpoint(dir.path() / "x.ckpt", 8), InputError);
  EXPECT_THROW(load_checkpoint(dir.path() / "missing.ckpt", 7), InputError);
  dir.write("garbage.ckpt", "not a checkpoint at all");
  EXPECT_THROW(load_checkpoint(dir.path() / "garbage.ckpt", 7), InputError);
  // truncated
  std::ifstream in(dir.path() / "x.ckpt", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir.path() / "cut.ckpt", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    load_checkpoint(dir.path() / "cut.ckpt", 7);
    FAIL() << "a truncated checkpoint loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

std::string load_error(const std::filesystem::path& file) {
  try {
    load_checkpoint(file, 7);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Before its CRC-32, a flipped byte deep in the pairs corrupted the heap on resume, and
// an overwritten step counter was taken as it came
TEST(Checkpoint, FlippedBytesOrAnOverwrittenStepAreRefusedNamingTheFile) {
  const scene_test::TempDir dir;
  Heap a = falling_heap();
  for (int i = 0; i < 300; ++i) dem::step(a.model, a.state);
  save_checkpoint(dir.path() / "x.ckpt", a.state, 7);
  const std::string bytes = bytes_of(dir.path() / "x.ckpt");
  ASSERT_NO_THROW(load_checkpoint(dir.path() / "x.ckpt", 7));

  std::string flipped = bytes;
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 16; ++i) flipped[i] = char(~flipped[i]);
  const auto flipped_file = dir.write("flipped.ckpt", flipped);
  std::string message = load_error(flipped_file);
  EXPECT_EQ(message.rfind(flipped_file.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("CRC-32"), std::string::npos) << message;

  // the step counter follows the magic, the version, the model hash and the time
  std::string stepped = bytes;
  const std::int64_t step = 123456789;
  std::memcpy(stepped.data() + 8 + 4 + 8 + 8, &step, sizeof step);
  EXPECT_NE(load_error(dir.write("stepped.ckpt", stepped)).find("CRC-32"), std::string::npos);

  EXPECT_FALSE(load_error(dir.write("short.ckpt", bytes.substr(0, bytes.size() - 1))).empty());
  EXPECT_FALSE(load_error(dir.write("long.ckpt", bytes + "x")).empty());
}


// A bool holding a byte other than 0 or 1 is undefined behaviour once the engine reads
// it; the fuzzer found such a plane cache flag behind a valid CRC-32
// (fuzz/regressions/checkpoint/). Every stored flag is checked before the State is used.
TEST(Checkpoint, AFlagThatIsNeitherZeroNorOneIsRefusedNamingTheFile) {
  const scene_test::TempDir dir;
  Heap a = falling_heap();
  for (int i = 0; i < 300; ++i) dem::step(a.model, a.state);
  ASSERT_FALSE(a.state.neighbours.particle_pairs.empty());
  ASSERT_FALSE(a.state.bodies.empty());
  const unsigned char two = 2;
  const auto poke_and_load = [&](const std::string& name, auto&& flag_of) {
    dem::State poked = a.state;
    std::memcpy(static_cast<void*>(&flag_of(poked)), &two, 1);
    const auto file = dir.path() / name;
    save_checkpoint(file, poked, 7);
    return load_error(file);
  };
  const std::string plane = poke_and_load("plane.ckpt", [](dem::State& s) -> bool& {
    return s.neighbours.particle_pairs.front().plane.valid;
  });
  EXPECT_EQ(plane.rfind((dir.path() / "plane.ckpt").string() + ": ", 0), 0u) << plane;
  EXPECT_NE(plane.find("plane cache"), std::string::npos) << plane;
  const std::string body =
      poke_and_load("body.ckpt", [](dem::State& s) -> bool& { return s.bodies.front().active; });
  EXPECT_NE(body.find("active flag is neither 0 nor 1"), std::string::npos) << body;
  const std::string lists = poke_and_load("lists.ckpt", [](dem::State& s) -> bool& { return s.neighbours.valid; });
  EXPECT_NE(lists.find("valid flag is neither 0 nor 1"), std::string::npos) << lists;
}

// A particle far outside the domain overflowed the neighbour grid's cell index (the
// fuzzer's second checkpoint finding); a body with a NaN pose gave NaN forces. Both are
// refused against the model before the first step.
TEST(Checkpoint, AStateOutsideTheModelsDomainOrWithANonFiniteBodyDoesNotFitIt) {
  Heap a = falling_heap();
  for (int i = 0; i < 50; ++i) dem::step(a.model, a.state);
  ASSERT_NO_THROW(check_checkpoint_fits_model(a.state, a.model, "x.ckpt"));
  const auto fit_error = [&](const dem::State& s) {
    try {
      check_checkpoint_fits_model(s, a.model, "x.ckpt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  dem::State far = a.state;
  far.particles.position_m[3].x() = 1e300;
  EXPECT_NE(fit_error(far).find("particle 3 lies outside the scene's domain"), std::string::npos) << fit_error(far);
  dem::State huge = a.state;
  huge.particles.size_m[5] = 1e200;
  EXPECT_NE(fit_error(huge).find("particle 5"), std::string::npos);
  dem::State lost = a.state;
  lost.bodies[0].pose.position_m.z() = std::nan("");
  EXPECT_NE(fit_error(lost).find("body 0 has a non-finite pose"), std::string::npos) << fit_error(lost);
}

}  // namespace
}  // namespace scene
