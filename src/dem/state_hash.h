// A 64-bit fingerprint of the dynamic State, for determinism checks.
#pragma once

#include <cstdint>

#include "dem/state.h"

namespace dem {

std::uint64_t state_hash(const State& state);

}  // namespace dem
