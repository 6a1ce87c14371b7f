// How the simulated forces respond to one physical parameter, learnt from a few
// runs: the force difference delta(theta) = run(theta) - run(theta0) is known at
// the probe values (and is 0 at theta0) and interpolated between them, per sample,
// by the quadratic through the three nearest known values (exact for a linear or
// quadratic response; beyond the probes it extrapolates, and says so).
//
// Probe runs use the same pile seed as the reference run (common random numbers):
// the difference then shows the parameter, with much of the chaos cancelled. Not for an
// effect whose probes make other grains (particle_size): there the reference is the runs'
// mean (diagnosis.h).
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "analysis/record.h"

namespace analysis {

// Runs the scene with these `--set` overrides and returns its forces.csv record.
using Simulator = std::function<Record(const std::vector<std::string>& overrides)>;
// Makes the runs of these override sets at once (side by side, or on a cluster), so that
// the Simulator's later calls for them find them made. The records do not depend on it.
using RunBatch = std::function<void(const std::vector<std::vector<std::string>>& requests)>;

struct PhysicalResponse {
  std::string effect;
  double baseline = 0.0;
  std::vector<double> values;              // sorted, baseline included
  std::vector<Record> deltas;              // per value: forces (and times) on the grid; 0 at baseline
  // per value: the variance of each delta sample (N^2) from the chaos of the runs it was learnt
  // from, 0 at the baseline; empty when not known (a response learnt on one pile)
  std::vector<Record> noise_variances;
  double probe_min() const { return values.front(); }
  double probe_max() const { return values.back(); }
  // delta forces at theta, per component, on the grid
  Record delta_at(double theta) const;
  // the variance of delta_at(theta) per sample (N^2): the probes' noise through the same
  // interpolation (independent runs: the sum of the squared weights times their variances),
  // held at the outermost probe's beyond the probes (an extrapolation's growing noise is no
  // measurement, and a fit that would go there is probed further out: next_probe_outward);
  // an empty record when noise_variances is
  Record noise_variance_at(double theta) const;
  // adds a simulated point to a response of one pile (no noise_variances), keeping values sorted
  void add(double theta, Record delta);
};

// On the grid times: each series of the record by linear interpolation, the end
// values held beyond its range (a probe run may end a little earlier).
Record on_grid(const Record& record, std::span<const double> grid_s);

// delta = run - reference, forces only (same grid)
Record force_difference(const Record& run, const Record& reference);

// The mean of responses learnt on several piles (the same values, each delta averaged):
// on one pile the difference a parameter makes is mostly the chaos it sets off (the fine
// small dig, penetration fx for 25 deg of bucket friction instead of 35: +66, +30, -54 N on
// piles 1-3), the systematic part shows in the mean. Throws std::invalid_argument for none
// or for responses at different values.
//
// Its noise_variances are the piles' sample variance over their number (needs two or more
// piles): the chaos left in the mean. A fit of a weak response must not take that chaos for
// the response (effect_model_fit.h: the score less the noise's expected share).
PhysicalResponse mean_response(std::span<const PhysicalResponse> piles);

// Where to probe next when a fit lands at the edge of what was learnt. The response beyond
// the outermost probes is an extrapolation of the quadratic through the last three values,
// and on chaotic runs that curve is mostly noise: on the small dig (six records of a hidden
// 15 deg bucket friction) the probes at 25 and 45 deg extrapolated to a third of the real
// response at 15, and the fit stopped at 26.5 deg. So when the fitted value lies in the outer
// half of the last interval at either end (or beyond it), one more probe a step of that
// interval further out, clamped to [min, max]; nullopt when the fit lies inside, or when that
// end already sits at the limit. known: the sorted values learnt, two or more.
std::optional<double> next_probe_outward(std::span<const double> known, double fitted, double min, double max);

}  // namespace analysis
