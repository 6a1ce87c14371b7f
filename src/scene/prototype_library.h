// Loads the particle prototype library (assets/prototypes.yaml).
#pragma once

#include <filesystem>
#include <vector>

#include "dem/particle_shape.h"

namespace scene {

// Throws scene::InputError naming file:line:column on bad content.
std::vector<dem::ParticleShape> load_prototype_library(const std::filesystem::path& file);

}  // namespace scene
