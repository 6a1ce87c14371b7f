// The values a scene gives the catalogue's physical effects (effect_catalogue.h):
// what the model a run was made from has, so that a diagnosis probes around it and
// a relative effect (particle_size) multiplies the scene's own soil.size_scale.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace app {

// effect name -> the scene's value of its key (absent key: the reader's default; the
// bucket mesh, a file, is left out). Throws scene::InputError on a bad scene.
std::vector<std::pair<std::string, double>> scene_effect_values(const std::filesystem::path& scene,
                                                                std::span<const std::string> overrides);

}  // namespace app
