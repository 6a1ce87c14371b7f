#include "app/run_settings.h"

#include <fstream>

#include "app/test_bed.h"
#include "scene/atomic_file.h"
#include "scene/input_error.h"

namespace app {

RunSettings read_run_settings(const scene::Config& cfg) {
  const std::filesystem::path assets = default_asset_dir();
  RunSettings s{scene::read_pile_scene(cfg, assets / "prototypes.yaml"), scene::read_bucket(cfg, assets / "bucket.obj"),
                scene::read_trajectory_settings(cfg.section("trajectory")), scene::read_dig_settings(cfg),
                read_render_output_settings(cfg.section("render"))};
  s.render.operator_force_limit_N = s.trajectory.operator_settings.force_limit_N;  // the plot's first range
  cfg.reject_unused();
  if (s.dig.sample_interval_s < s.pile.engine.model.dt_s)
    cfg.fail("output.sample_interval_s", "below the time step " + scene::format_number(s.pile.engine.model.dt_s) +
                                             " s: a load-cell row is the mean over at least one step");
  if (s.dig.snapshot_interval_s > 0.0 && s.dig.snapshot_interval_s < s.pile.engine.model.dt_s)
    cfg.fail("output.snapshot_interval_s", "below the time step " + scene::format_number(s.pile.engine.model.dt_s) +
                                               " s: a snapshot a step at most (0: none)");
  return s;
}

void write_run_request(const std::filesystem::path& run_dir, const std::filesystem::path& scene_file,
                       const std::vector<std::string>& overrides) {
  std::string request = std::filesystem::absolute(scene_file).string() + "\n";
  for (const std::string& o : overrides) request += o + "\n";
  scene::write_file_atomically(run_dir / kRunRequestFile, request);
}

std::vector<std::string> read_run_request(const std::filesystem::path& run_dir, std::filesystem::path& scene_file) {
  const std::filesystem::path file = run_dir / kRunRequestFile;
  std::ifstream in(file);
  if (!in)
    throw scene::InputError(file.string() + ": cannot open it (is " + run_dir.string() +
                            " a `bucketdem run` directory?)");
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw scene::InputError(file.string() + ":1: expected the scene file on the first line");
  scene_file = line;
  std::vector<std::string> overrides;
  while (std::getline(in, line))
    if (!line.empty()) overrides.push_back(line);
  return overrides;
}

}  // namespace app
