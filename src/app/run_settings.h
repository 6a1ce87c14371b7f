// Everything `bucketdem run` reads from a scene, read in one place so that the run and
// the commands that replay a run (render) see the same scene the same way; and the
// run directory's request file (the scene and its --set overrides).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/run_renderer.h"
#include "scene/bucket_settings.h"
#include "scene/config.h"
#include "scene/dig_settings.h"
#include "scene/pile_scene.h"
#include "scene/trajectory_settings.h"

namespace app {

struct RunSettings {
  scene::PileScene pile;
  scene::Bucket bucket;
  scene::TrajectorySettings trajectory;
  scene::DigSettings dig;
  RenderOutputSettings render;
};

// Reads every section and rejects unused keys: a bad scene stops here (scene::InputError).
RunSettings read_run_settings(const scene::Config& cfg);

// run_dir/run-request.txt: the scene file on the first line, one override a line after it
inline constexpr const char* kRunRequestFile = "run-request.txt";
void write_run_request(const std::filesystem::path& run_dir, const std::filesystem::path& scene_file,
                       const std::vector<std::string>& overrides);
// returns the overrides; throws scene::InputError naming the file
std::vector<std::string> read_run_request(const std::filesystem::path& run_dir, std::filesystem::path& scene_file);

}  // namespace app
