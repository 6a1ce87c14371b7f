// The benchmark's settled bed of mixed polyhedra, cached on disk.
#pragma once

#include <cstdint>
#include <filesystem>

#include "dem/model.h"
#include "dem/state.h"

namespace app {

struct TestBed {
  dem::Model model;
  dem::State state;
};

// BUCKETDEM_ASSETS if set, else scene::asset_dir() (the installed or the source tree's assets/)
std::filesystem::path default_asset_dir();

// A box of N particles (GSD 10-20 mm, D50 14 mm, the six prototypes in equal
// numbers) settled under gravity; loaded from cache_dir if made before with the
// same inputs, else made and saved there.
TestBed make_settled_bed(const std::filesystem::path& asset_dir, int particles, std::uint64_t seed,
                         const std::filesystem::path& cache_dir, bool verbose);

struct MemoryUse {
  double state_bytes = 0;      // what a checkpoint holds: particles, bodies, pairs with history
  double workspace_bytes = 0;  // derived per-step arrays
};
MemoryUse memory_use(const dem::State& state);

}  // namespace app
