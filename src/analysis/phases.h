// The phases of a dig, found from the trajectory and the pile's resistance:
//
//   approach         before the bucket touches the pile,
//   penetration      in contact, moving mainly horizontally into the pile,
//   rotate_and_lift  in contact, the bucket curling (pitch changing) or rising
//                    more than it advances,
//   separated        after contact with the pile ends.
//
// Contact is the pile-resistance force above contact_threshold_N for at least
// min_run_samples in a row; it begins at the first such run and ends after the
// last. The resistance is the horizontal-plane force (fx, fy) less its
// baseline over the record's first baseline_window_s: the vertical force is no
// use here, since it carries the payload's weight after separation.
//
// Rates come from central differences over +-derivative_half_window_s. A sample
// is "rotating or lifting" when |d pitch/dt| >= pitch_rate_threshold_deg_s or
// dz/dt >= lift_rate_threshold_m_s and dz/dt > |dx/dt|. rotate_and_lift begins at
// the first contact sample from which that holds for min_phase_duration_s (an
// operator's brief correction is not a phase change) and lasts until contact
// ends; the contact samples before it are penetration. Phases are therefore
// contiguous and in this order; a phase may be empty.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "analysis/record.h"

namespace analysis {

enum class Phase { approach = 0, penetration, rotate_and_lift, separated };
inline constexpr std::array<Phase, 4> kAllPhases = {Phase::approach, Phase::penetration, Phase::rotate_and_lift,
                                                    Phase::separated};
std::string_view phase_name(Phase phase);  // "approach", "penetration", "rotate and lift", "separated"

struct PhaseOptions {
  double contact_threshold_N = 5.0;
  std::size_t min_run_samples = 3;
  double baseline_window_s = 1.0;
  double derivative_half_window_s = 0.1;
  double pitch_rate_threshold_deg_s = 3.0;
  double lift_rate_threshold_m_s = 0.01;
  // the rate window widens a wiggle by 2 x derivative_half_window_s, so this must
  // exceed that plus the longest correction to ignore (0.3 s)
  double min_phase_duration_s = 0.5;
};

// one sample's inputs
struct PhaseSamples {
  std::span<const double> time_s;
  std::span<const double> x_m;
  std::span<const double> z_m;
  std::span<const double> pitch_deg;
  std::span<const double> resistance_N;  // pile resistance, baseline removed (see above)
};

struct PhaseInterval {
  Phase phase;
  std::size_t begin = 0;  // first sample
  std::size_t end = 0;    // one past the last sample
  double begin_s = 0.0;   // time of the first sample
  double end_s = 0.0;     // time of the last sample
};

struct PhaseSegmentation {
  std::vector<Phase> labels;             // one per sample
  std::vector<PhaseInterval> intervals;  // non-empty phases, in time order
  // the samples of a phase (empty if absent)
  const PhaseInterval* find(Phase phase) const;
};

PhaseSegmentation find_phases(const PhaseSamples& samples, const PhaseOptions& options = {});
// From a record with a trajectory: resistance = |(fx, fy) - baseline|.
PhaseSegmentation find_phases(const Record& record, const PhaseOptions& options = {});

}  // namespace analysis
