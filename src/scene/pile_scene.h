// Everything a scene says about making its pile, read into one place: the engine
// model with the bin's bodies, the bin, the pile protocol's settings, the seed, and
// the key of the pile cache (a hash of every input that shapes the pile, and of
// nothing else: the bucket's friction or trajectory do not make a new pile).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "scene/bin_settings.h"
#include "scene/config.h"
#include "scene/model_settings.h"
#include "scene/pile_settings.h"

namespace scene {

// bumped when the protocol or the engine changes what it makes from the same inputs
// (v2: the engine's closed-form overlaps and direct search, other last bits; v3: the
// contact dashpots on the effective mass at the contact point, other piles; v4: the fill
// stops on the surface layer's height, not a percentile over the whole depth)
inline constexpr const char* kPileRecipe = "pile-v4";

struct PileScene {
  EngineSettings engine;  // engine.model holds the bin's bodies (and the half-domain mirror)
  BinBodies bin;
  PileSettings pile;
  std::uint64_t seed = 1;
  std::uint64_t key = 0;
  std::string key_text;   // what the key hashes (for "why was the pile regenerated?")
};

PileScene read_pile_scene(const Config& cfg, const std::filesystem::path& default_prototypes_file);

// "1f3a...": the key as 16 hex digits (cache file names)
std::string hex_key(std::uint64_t key);

}  // namespace scene
