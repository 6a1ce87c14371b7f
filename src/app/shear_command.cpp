// bucketdem shear: a DEM direct-shear test of a scene's grains (app/shear_test.h,
// docs/shear-test.md), for the friction angles of the simulated material.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "app/cli.h"
#include "app/commands.h"
#include "app/run_settings.h"
#include "app/shear_test.h"
#include "app/test_bed.h"
#include "scene/atomic_file.h"
#include "scene/csv_writer.h"
#include "scene/json_file.h"
#include "scene/model_settings.h"
#include "scene/output_folder.h"

namespace app {
namespace {

constexpr const char* kDescription =
    R"(A DEM shear test of the scene's grains (its soil and contact sections; its shear:
section, docs/shear-test.md): shear.kind box, a split box whose lower half moves under the
upper half (phi between grains); plate, a box of grains on a bucket-material plate that
slides beneath them (delta). The grains are dropped in, settled, struck off at
shear.height_m and settled; the normal force is the weight of the grains above the sheared
plane. Writes DIR/shear.csv (the force on the lower half every shear.sample_interval_s) and
DIR/shear.json (the peak and the residual friction angle). No checkpoints: a test takes
minutes.
)";

constexpr const char* kFooter = R"(Exit codes: 0 done, 2 bad command line, 3 bad scene, 4 the simulation blew up, 5 an
output file or folder cannot be written.
)";

struct ShearCommandLine {
  std::string scene, out;
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false;
};

double angle_deg(double ratio) { return std::atan(ratio) * 180.0 / std::numbers::pi; }

// the largest mean ratio over `window` consecutive samples: the peak, its noise smoothed
double peak_ratio(const ShearResult& r, size_t window) {
  double best = std::nan("");
  for (size_t k = 0; k + window <= r.samples.size(); ++k) {
    double shear = 0.0, normal = 0.0;
    for (size_t j = k; j < k + window; ++j) {
      shear += r.samples[j].shear_N;
      normal += plane_normal_N(r, r.samples[j]);
    }
    const double ratio = shear / normal;
    if (!(ratio <= best)) best = ratio;
  }
  return best;
}

void write_outputs(const std::filesystem::path& dir, const ShearCommandLine& c, const scene::ShearSettings& s,
                   const ShearResult& r, std::uint64_t seed, double wall_s) {
  scene::CsvWriter csv(dir / "shear.csv", {"time_s", "displacement_m", "shear_N", "normal_N"},
                       {"# bucketdem shear: the soil's force on the lower half (shear_N against its motion, normal_N "
                        "down), averaged over each row's interval"});
  for (const ShearSample& q : r.samples) csv.row({q.time_s, q.displacement_m, q.shear_N, q.normal_N});
  csv.save();
  const double residual = mean_ratio(r, 0.5 * s.displacement_m, s.displacement_m);
  const double peak = peak_ratio(r, 10);
  double normal = 0.0;  // the plane's mean normal force over the residual window
  int n = 0;
  for (const ShearSample& q : r.samples)
    if (q.displacement_m >= 0.5 * s.displacement_m) normal += plane_normal_N(r, q), ++n;
  normal /= std::max(n, 1);
  const scene::Json json{{"scene", c.scene},
                         {"overrides", c.overrides},
                         {"kind", s.kind == scene::ShearKind::box ? "box" : "plate"},
                         {"seed", seed},
                         {"grains", r.grains},
                         {"grains_above_plane", r.grains_above_plane},
                         {"weight_above_plane_N", r.weight_above_N},
                         {"weight_below_plane_N", r.weight_below_N},
                         {"residual_normal_N", normal},
                         {"area_m2", r.area_m2},
                         {"normal_stress_Pa", normal / r.area_m2},
                         {"specimen_unit_weight_kN_m3", r.specimen_unit_weight_N_m3 / 1000.0},
                         {"preparation_time_s", r.preparation_time_s},
                         {"displacement_m", s.displacement_m},
                         {"residual_window_m", {0.5 * s.displacement_m, s.displacement_m}},
                         {"residual_ratio", residual},
                         {"residual_angle_deg", angle_deg(residual)},
                         {"peak_ratio", peak},
                         {"peak_angle_deg", angle_deg(peak)},
                         {"wall_time_s", wall_s},
                         {"particle_steps_per_s", r.particle_steps / std::max(wall_s, 1e-9)}};
  scene::write_file_atomically(dir / "shear.json", scene::json_text(json) + "\n");
  std::printf("shear: %d grains, normal %.2f N (%.0f Pa): peak %.2f deg, residual %.2f deg (%.3g to %.3g m); %s\n",
              r.grains, normal, normal / r.area_m2, angle_deg(peak), angle_deg(residual), 0.5 * s.displacement_m,
              s.displacement_m, (dir / "shear.json").string().c_str());
}

}  // namespace

int shear_command(const Args& args) {
  ShearCommandLine c;
  CLI::App app(kDescription, "bucketdem shear");
  set_up_command(app, kFooter);
  app.add_option("SCENE", c.scene, "the scene file")->required()->type_name("");
  add_text(app, "--out", c.out, "DIR", "output folder (default: output/shear/<scene file name without .yaml>)");
  add_repeatable(app, "--set", c.overrides, "KEY=VALUE", "override any scene value, e.g. --set shear.height_m=0.1");
  add_integer(app, "--threads", c.threads, 0, 1024, "OpenMP threads (0: all cores); results do not depend on it");
  add_flag(app, "--quiet", c.quiet, "no progress output");
  if (parse_command_line(app, args)) return kExitOk;
  if (c.threads > 0) omp_set_num_threads(c.threads);
  const scene::Config cfg = scene::Config::load(c.scene, c.overrides);
  const scene::ShearSettings s = scene::read_shear_settings(cfg);
  const RunSettings run = read_run_settings(cfg);  // the rest of the scene checked, unknown keys refused
  const std::filesystem::path dir = c.out.empty()
                                        ? std::filesystem::path("output/shear") / std::filesystem::path(c.scene).stem()
                                        : std::filesystem::path(c.out);
  scene::create_output_folder(dir);
  const auto t0 = std::chrono::steady_clock::now();
  const ShearResult r =
      run_shear_test(run.pile.engine.model, run.pile.engine.gsd, s, run.pile.seed, [&](const std::string& line) {
        if (!c.quiet) std::fprintf(stderr, "bucketdem shear: %s\n", line.c_str());
      });
  write_outputs(dir, c, s, r, run.pile.seed,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return kExitOk;
}

}  // namespace app
