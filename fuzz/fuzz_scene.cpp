// The scene loader: a scene file with its `--set` overrides, read by every section
// reader of the scene layer and checked for unused keys (the `render` section, read by
// the app, is taken as read). Input: the scene's YAML; each line "#set key=value" (a YAML
// comment) is also an override. The input lies in a copy of scenes/ (its files linked),
// so that `extends:` and relative asset paths resolve as in the real folder.
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "scene/bucket_settings.h"
#include "scene/config.h"
#include "scene/config_loader.h"
#include "scene/dig_settings.h"
#include "scene/pile_scene.h"
#include "scene/trajectory_settings.h"

namespace fs = std::filesystem;

namespace {

// work_dir()/scenes with a link to every file of scenes/, and work_dir()/assets -> assets/
fs::path scene_folder() {
  const fs::path source(BUCKETDEM_SOURCE_DIR);
  const fs::path dir = fuzz::work_dir() / "scenes";
  fs::create_directories(dir);
  for (const fs::directory_entry& e : fs::directory_iterator(source / "scenes"))
    if (!fs::exists(dir / e.path().filename())) fs::create_symlink(e.path(), dir / e.path().filename());
  if (!fs::exists(fuzz::work_dir() / "assets")) fs::create_directory_symlink(source / "assets", fuzz::work_dir() / "assets");
  return dir;
}

std::vector<std::string> overrides_in(std::string_view text) {
  std::vector<std::string> out;
  for (size_t at = 0; at < text.size();) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = text.substr(at, end - at);
    if (line.starts_with("#set ")) out.emplace_back(line.substr(5));
    at = end + 1;
  }
  return out;
}

void mark_used(const scene::ConfigNode& node) {
  node.used = true;
  for (const scene::ConfigNode& item : node.items) mark_used(item);
  for (const auto& [key, member] : node.members) mark_used(member);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  static const fs::path dir = scene_folder();
  const std::string_view text = fuzz::as_text(data, size);
  const fs::path file = fuzz::write_input(dir / "fuzz-input.yaml", text);
  const std::vector<std::string> overrides = overrides_in(text);
  fuzz::accept_or_refuse([&] {
    scene::LoadedConfig loaded = scene::load_config(file, overrides);
    if (scene::ConfigNode* render = loaded.root.find("render")) mark_used(*render);
    const scene::Config cfg(std::move(loaded));
    const fs::path assets = fuzz::work_dir() / "assets";
    (void)scene::read_pile_scene(cfg, assets / "prototypes.yaml");
    (void)scene::read_bucket(cfg, assets / "bucket.obj");
    (void)scene::read_trajectory_settings(cfg.section("trajectory"));
    (void)scene::read_dig_settings(cfg);
    cfg.reject_unused();
  });
  return 0;
}
