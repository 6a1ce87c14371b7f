// bucketdem step-check: is a scene's time step stable on its own settled pile? Steps the
// cached pile at fractions of the scene's step and counts the grains caught in the
// leapfrog's period-two limit cycle (dem/period_two_motion.h).
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/commands.h"
#include "app/run_settings.h"
#include "dem/period_two_motion.h"
#include "dem/step.h"
#include "scene/checkpoint.h"
#include "scene/input_error.h"
#include "scene/pile_scene.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Loads the scene's pile (from the cache, as `bucketdem run` would use it, or --pile)
and, for each fraction F of --fractions, steps a copy of it for --steps steps at F times
the scene's time step, then one step more, and counts the grains whose velocity, or
angular velocity times half their size, reverses over that step at more than 5 mm/s.
A stable step leaves none: the elastic vibration of a settled pile decays. A step past
a mode's stability limit keeps the grains of that mode turning round at every step (the
leapfrog's period-two limit cycle), bounded by the contacts that open or slip in each
swing. Prints one markdown table row per fraction (docs/engine.md, "Time step").
)";

constexpr const char* kFooter = R"(Exit codes: 0 done, 2 bad command line, 3 bad scene, no pile for it or a bad checkpoint,
4 the simulation blew up.
)";

struct StepCheckCommandLine {
  std::string scene, cache = "output/cache";
  std::filesystem::path pile;
  std::vector<std::string> overrides, fractions{"1", "0.8", "0.6", "0.5"};
  int steps = 300, threads = 0;
};

double fraction_of(const std::string& text) {
  std::size_t used = 0;
  double f = 0.0;
  try {
    f = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(f > 0.0 && f <= 1.0))
    throw usage_error("--fractions: expects numbers in (0, 1], got '" + text + "'");
  return f;
}

void print_row(double fraction, const dem::Model& model, const dem::State& pile, int steps) {
  dem::Model m = model;
  m.dt_s = fraction * model.dt_s;
  dem::State s = pile;
  for (int k = 0; k < steps; ++k) dem::step(m, s);
  const dem::State before = s;
  dem::step(m, s);
  const dem::PeriodTwoMotion p = dem::period_two_motion(before, s);
  std::printf("| %.2f | %.3e | %d (%.1f %%) | %d | %d | %.3f | %.2e |\n", fraction, m.dt_s, p.grains,
              100.0 * p.grains / static_cast<double>(s.particles.size()), p.translating, p.rotating, p.energy_share,
              p.kinetic_energy_J_kg);
  std::fflush(stdout);
}

}  // namespace

int step_check_command(const Args& args) {
  StepCheckCommandLine c;
  CLI::App app(kDescription, "bucketdem step-check");
  set_up_command(app, kFooter);
  app.add_option("SCENE", c.scene, "the scene file")->required()->type_name("");
  add_repeatable(app, "--set", c.overrides, "KEY=VALUE", "override any scene value, as for bucketdem run");
  add_list(app, "--fractions", c.fractions, "F", "fractions of the scene's time step to try, each in (0, 1]");
  add_integer(app, "--steps", c.steps, 0, 100'000'000, "steps before the one compared (a stable step's vibration decays)");
  add_text(app, "--cache", c.cache, "DIR", "where the piles are kept (DIR/piles)");
  add_path(app, "--pile", c.pile, "FILE", "a pile checkpoint of this scene instead of the cached one (e.g. a .partial.ckpt)");
  add_integer(app, "--threads", c.threads, 0, 1024, "OpenMP threads (0: all cores); results do not depend on it");
  if (parse_command_line(app, args)) return kExitOk;
  std::vector<double> fractions;
  for (const std::string& f : c.fractions) fractions.push_back(fraction_of(f));
  if (c.threads > 0) omp_set_num_threads(c.threads);
  const RunSettings run = read_run_settings(scene::Config::load(c.scene, c.overrides));
  const scene::PileScene& ps = run.pile;
  const std::filesystem::path file =
      c.pile.empty() ? std::filesystem::path(c.cache) / "piles" / ("pile-" + scene::hex_key(ps.key) + ".ckpt") : c.pile;
  if (!std::filesystem::exists(file))
    throw scene::InputError(file.string() + ": no pile for this scene (make it with bucketdem run, or give --pile)");
  const dem::State pile = scene::load_checkpoint(file, ps.key);
  scene::check_checkpoint_fits_model(pile, ps.engine.model, file);
  std::printf("%s: %zu grains at t = %.3f s, %d steps at each step\n\n", file.string().c_str(), pile.particles.size(),
              pile.time_s, c.steps);
  std::printf("| fraction | step (s) | grains turning round | velocity | angular velocity | their share of the kinetic energy | kinetic energy (J/kg) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (double f : fractions) print_row(f, ps.engine.model, pile, c.steps);
  return kExitOk;
}

}  // namespace app
