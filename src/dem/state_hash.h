// A 64-bit fingerprint of the dynamic State, for determinism checks.
#pragma once

#include <cstdint>
#include <string_view>

#include "dem/state.h"

namespace dem {

std::uint64_t state_hash(const State& state);

// The same FNV-1a over text: stable across builds and machines (cache keys).
std::uint64_t text_hash(std::string_view text);

}  // namespace dem
