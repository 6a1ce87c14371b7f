#include "app/scene_effect_values.h"

#include "analysis/effect_catalogue.h"
#include "scene/config.h"

namespace app {

std::vector<std::pair<std::string, double>> scene_effect_values(const std::filesystem::path& scene,
                                                                std::span<const std::string> overrides) {
  const scene::Config cfg = scene::Config::load(scene, overrides);
  std::vector<std::pair<std::string, double>> values;
  for (const analysis::EffectInfo& e : analysis::effect_catalogue()) {
    if (e.kind != analysis::EffectKind::physical || e.id == analysis::Effect::bucket_geometry) continue;
    // the run's readers default an absent size_scale to 1 and the others to the catalogue's baseline
    values.emplace_back(e.name, cfg.get<double>(e.scene_key, e.relative ? 1.0 : e.baseline));
  }
  return values;
}

}  // namespace app
