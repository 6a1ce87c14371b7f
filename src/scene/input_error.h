// Errors in user input files (scenes, assets, data): the message names the
// file, line and column where known, and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace scene {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace scene
