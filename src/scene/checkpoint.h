// Checkpoints: the whole dynamic State (particles, bodies, neighbour lists with
// their contact history, time) in a binary file, so that a run resumed from one
// continues bit-identically. The Model is not stored; its hash is, and loading
// refuses a checkpoint made with another Model. A format version leads the file and
// a CRC-32 (zlib) of all the bytes before it ends it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "dem/model.h"
#include "dem/state.h"
#include "scene/input_error.h"

namespace scene {

// extra: the caller's own bytes (a run's progress), saved in the same file so that
// the two can never come from different moments.
void save_checkpoint(const std::filesystem::path& file, const dem::State& state, std::uint64_t model_hash,
                     const std::string& extra = {});

// A checkpoint made for another Model (the scene was edited since it was written).
struct CheckpointModelMismatch : InputError {
  explicit CheckpointModelMismatch(const std::filesystem::path& file);
};

// Throws scene::InputError naming the file if it is missing, truncated, of another format
// version, damaged (its CRC-32 does not match) or inconsistent (an index out of range),
// and CheckpointModelMismatch if it was made for a different model hash.
dem::State load_checkpoint(const std::filesystem::path& file, std::uint64_t expected_model_hash,
                           std::string* extra = nullptr);

// Throws InputError naming the file if a loaded State does not fit the model it is to be
// stepped with: a shape index beyond its shapes, other bodies or parts, a particle that is
// not finite or has no size or mass. (The model hash says the scene is the same; this
// keeps a checkpoint written by another build, or a forged one, from indexing past the
// model's arrays.)
void check_checkpoint_fits_model(const dem::State& state, const dem::Model& model, const std::filesystem::path& file);

// the model hash stored in a checkpoint file
std::uint64_t checkpoint_model_hash(const std::filesystem::path& file);

}  // namespace scene
