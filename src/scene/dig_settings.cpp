#include "scene/dig_settings.h"

#include "scene/config_range.h"

namespace scene {

DigSettings read_dig_settings(const Config& cfg) {
  const DigSettings d;
  DigSettings s;
  const Config dig = cfg.section("dig");
  s.duration_s = dig.get<double>("duration_s", d.duration_s, Range::positive(), "s",
                                 "longest dig (simulated time from its start); the run ends there");
  s.hold_s = dig.get<double>("hold_s", d.hold_s, Range::at_least(0.0), "s",
                             "the run ends after the bucket has held its pose this long (or a CSV trajectory ended)");
  const Config out = cfg.section("output");
  s.sample_interval_s = out.get<double>("sample_interval_s", d.sample_interval_s, Range::positive(), "s",
                                        "load-cell sampling interval (0.01: 100 Hz like the rig)");
  s.snapshot_interval_s = out.get<double>("snapshot_interval_s", d.snapshot_interval_s, Range::at_least(0.0), "s",
                                          "simulated time between VTK snapshots of the particles (0: none)");
  s.checkpoint_interval_s = out.get<double>("checkpoint_interval_s", d.checkpoint_interval_s, Range::positive(),
                                            "s", "wall-clock time between checkpoints (for --resume)");
  return s;
}

}  // namespace scene
