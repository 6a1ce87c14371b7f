// The scene's `pile:` section (docs/scene-format.md): the height H the pile is trimmed
// at, how far above H the box is filled, and when the particles count as settled.
#pragma once

#include "scene/config.h"

namespace scene {

// Settled: the fastest particle is slower than max_speed and the kinetic energy per
// unit mass is below the limit, at every check for hold_s on end (checks every
// check_interval_s of simulated time), but not before min_s into the stage. A stage
// that has not settled after max_s ends anyway and is reported as not settled.
struct SettleCriteria {
  double max_speed_m_s = 0.05;
  // mean 0.5 v^2: an rms speed of 2.4 cm/s. Measured: at beta_d = 0.02 the elastic
  // vibration of a packed pile keeps about 1e-4 J/kg long after every grain has stopped
  // moving (max speed < 5 cm/s), so a tighter limit would never be met
  double kinetic_energy_J_kg = 3e-4;
  double hold_s = 0.05;
  double min_s = 0.1;
  double max_s = 5.0;
  double check_interval_s = 0.01;
};

// slope: the paper's pile (the gate goes and the pile flows); bed: a level bed in the box
// (the gate stays; the fill settles, is struck off at H and settles again)
enum class PileMode { slope, bed };

struct PileSettings {
  PileMode mode = PileMode::slope;
  double height_m = 0.23;      // H: every particle whose centroid is above it is removed
  double fill_margin = 1.10;   // the box is filled until the settled surface reaches margin x H
  int max_fill_batches = 12;   // drops before giving up (the box too small for the GSD?)
  double fill_global_damping = 0.0;  // alpha_d while the batches fall and settle (not while the pile flows)
  double flow_min_s = 0.3;     // the pile flows at least this long after the gate goes
  // > 0: before the gate goes, every particle above the plane rising at this angle (deg)
  // from the gate's foot into the box is removed, so the slope is formed rather than left
  // to the free flow (which does not repeat for piles a few grains high). 0: the paper's
  // protocol.
  double cut_slope_deg = 0.0;
  // > 0: the gate rises at this speed (m/s) and goes once its lower edge clears the highest
  // grain; 0: it goes in one step (the paper's plate "removed quickly")
  double gate_lift_speed_m_s = 0.0;
  SettleCriteria settle;       // the flow and the trimmed pile
  // each drop into the box: loose, the next drop lands on it anyway
  SettleCriteria drop_settle = {0.2, 1e-3, 0.02, 0.1, 5.0, 0.01};
  bool half_domain = false;    // only y > 0, with a frictionless symmetry plate at y = 0
};

// Reads the section pile (cfg: the scene's root). Throws InputError.
PileSettings read_pile_settings(const Config& cfg);

}  // namespace scene
