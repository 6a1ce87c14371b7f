#include "app/pile_cache.h"

#include <chrono>
#include <cstddef>
#include <cstring>

#include "app/speed_meter.h"
#include "dem/particles.h"
#include "scene/binary_io.h"
#include "scene/checkpoint.h"
#include "scene/input_error.h"
#include "scene/output_folder.h"

namespace app {
namespace {

using Clock = std::chrono::steady_clock;

static_assert(sizeof(scene::PileProgress) == 64, "a field was added to PileProgress: copy it in progress_bytes");

// written from a copy with zeroed padding (after removed_by_trim and at the end), so that
// equal piles give equal cache files
std::string progress_bytes(const scene::PileProgress& p) {
  scene::PileProgress c;
  std::memset(static_cast<void*>(&c), 0, sizeof c);
  c.stage = p.stage;
  c.batches = p.batches;
  c.batch_settling = p.batch_settling;
  c.unsettled_stages = p.unsettled_stages;
  c.removed_by_trim = p.removed_by_trim;
  c.surface_m = p.surface_m;
  c.watch.stage_start_s = p.watch.stage_start_s;
  c.watch.quiet_since_s = p.watch.quiet_since_s;
  c.watch.next_check_s = p.watch.next_check_s;
  c.removed_by_cut = p.removed_by_cut;
  scene::BinaryWriter w;
  w.pod(c);
  return w.out;
}

scene::PileProgress progress_of(const std::string& bytes, const std::filesystem::path& file) {
  scene::PileProgress p;
  // piles cached before removed_by_cut existed end where it begins (nothing was cut)
  constexpr size_t kWithoutCut = offsetof(scene::PileProgress, removed_by_cut);
  if (bytes.size() == kWithoutCut) {
    std::memcpy(static_cast<void*>(&p), bytes.data(), kWithoutCut);
    p.removed_by_cut = 0;
    return p;
  }
  scene::BinaryReader r{bytes, 0, file.string()};
  r.pod(p);
  return p;
}

}  // namespace

Pile obtain_pile(const scene::PileScene& scene, const PileRequest& request, ProgressLine& progress,
                 const PileHooks& hooks) {
  const dem::Model& model = scene.engine.model;
  const std::filesystem::path dir = request.cache_dir / "piles";
  const std::string name = "pile-" + scene::hex_key(scene.key);
  Pile pile;
  pile.cache_file = dir / (name + ".ckpt");
  const std::filesystem::path partial = dir / (name + ".partial.ckpt");
  std::string extra;
  if (!request.regenerate && std::filesystem::exists(pile.cache_file)) {
    try {
      pile.state = scene::load_checkpoint(pile.cache_file, scene.key, &extra);
      scene::check_checkpoint_fits_model(pile.state, model, pile.cache_file);
      pile.protocol = progress_of(extra, pile.cache_file);
      pile.figures = scene::measure_pile(model, pile.state, scene.bin, scene.pile.height_m,
                                         scene.engine.gsd.max_size_m(), scene.pile.half_domain);
      progress.note("pile: reusing " + pile.cache_file.string() + " (" + std::to_string(pile.figures.particles) +
                    " particles)");
      return pile;
    } catch (const scene::InputError& e) {
      progress.note(std::string("pile: cached pile not usable (") + e.what() + "); making it again");
    }
  }
  scene::PileProgress start;
  if (!request.regenerate && std::filesystem::exists(partial)) {
    pile.state = scene::load_checkpoint(partial, scene.key, &extra);
    scene::check_checkpoint_fits_model(pile.state, model, partial);
    start = progress_of(extra, partial);
    progress.note("pile: resuming its generation from " + partial.string() + " at t = " +
                  std::to_string(pile.state.time_s) + " s");
    if (hooks.on_resume) hooks.on_resume(pile.state);
  } else {
    progress.note("pile: no pile in the cache for these inputs (key " + scene::hex_key(scene.key) +
                  "); making it, which takes a while");
    dem::init_bodies(model, pile.state);
  }
  scene::create_output_folder(dir);
  scene::PileProtocol protocol(model, scene.bin, scene.engine.gsd, scene.pile, scene.seed, start);
  const Clock::time_point t0 = Clock::now();
  Clock::time_point last_checkpoint = t0;
  SpeedMeter speed;
  speed.start(t0);
  // after each step: the video's frame, the speed meter, the progress line, the checkpoint
  scene::RunDriver& driver = protocol.driver();
  if (hooks.after_step) driver.add_hook(hooks.after_step);
  driver.add_hook([&](const dem::State& s) {
    pile.particle_steps += static_cast<double>(s.particles.size());
    speed.count(static_cast<double>(s.particles.size()));
  });
  driver.add_hook([&](const dem::State& s) {
    if (s.step % 50 == 0)
      progress.update("pile " + protocol.describe(), s.time_s, -1.0, speed.particle_steps_per_s(Clock::now()));
  });
  driver.add_hook([&](const dem::State& s) {
    const Clock::time_point now = Clock::now();
    if (std::chrono::duration<double>(now - last_checkpoint).count() < request.checkpoint_interval_wall_s) return;
    scene::save_checkpoint(partial, s, scene.key, progress_bytes(protocol.progress()));
    if (hooks.after_checkpoint) hooks.after_checkpoint(s);
    last_checkpoint = now;
  });
  driver.run(pile.state);
  pile.generation_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  pile.protocol = protocol.progress();
  pile.generated = true;
  scene::save_checkpoint(pile.cache_file, pile.state, scene.key, progress_bytes(pile.protocol));
  std::filesystem::remove(partial);
  pile.figures = scene::measure_pile(model, pile.state, scene.bin, scene.pile.height_m, scene.engine.gsd.max_size_m(),
                                     scene.pile.half_domain);
  progress.note("pile: made in " + std::to_string(static_cast<int>(pile.generation_wall_s)) + " s, " +
                std::to_string(pile.figures.particles) + " particles, saved to " + pile.cache_file.string());
  return pile;
}

}  // namespace app
