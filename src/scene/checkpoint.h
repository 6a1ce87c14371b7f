// Checkpoints: the whole dynamic State (particles, bodies, neighbour lists with
// their contact history, time) in a binary file, so that a run resumed from one
// continues bit-identically. The Model is not stored; its hash is, and loading
// refuses a checkpoint made with another Model.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "dem/state.h"

namespace scene {

// extra: the caller's own bytes (a run's progress), saved in the same file so that
// the two can never come from different moments.
void save_checkpoint(const std::filesystem::path& file, const dem::State& state, std::uint64_t model_hash,
                     const std::string& extra = {});

// Throws scene::InputError if the file is missing, truncated, of another format
// version, or was made for a different model hash.
dem::State load_checkpoint(const std::filesystem::path& file, std::uint64_t expected_model_hash,
                           std::string* extra = nullptr);

// the model hash stored in a checkpoint file
std::uint64_t checkpoint_model_hash(const std::filesystem::path& file);

}  // namespace scene
