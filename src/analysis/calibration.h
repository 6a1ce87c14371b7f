// Calibration (`bucketdem calibrate`): physical catalogue parameters fitted to one
// or several measured records together, by re-simulating the scene(s) at trial
// values chosen by a derivative-free bounded optimiser (NLopt's BOBYQA).
//
// Objective (N^2): the sum over records of each record's mean squared residual,
//   F(theta) = sum_r (1/n_r) sum_{i, c in fx,fz} (sim_r(theta)_c(t_i) - meas_r,c(t_i))^2,
// on the record's aligned grid (aligned_comparison.h: measurement preprocessed once,
// each run re-zeroed by the force-based contact detector). Per-record mean, not a
// chi^2 on the measurement noise: the misfit of a DEM run is dominated by the chaos of
// one pile realisation (a few N), not by the load cell's noise (tenths of N), so noise
// weights would not reflect the residuals' scale; and the grid is at the simulation
// step, so a longer or finer record has more samples without more information. Every
// record counts the same.
//
// Algorithm: LN_BOBYQA. It is bounded by construction (never simulates outside the
// bounds), and builds a quadratic model from 2p+1 points, which suits a least-squares
// objective and a budget of a dozen runs (each minutes long); SBPLX (Nelder-Mead) needs
// many more evaluations and COBYLA's linear models converge more slowly.
//
// Uncertainty: a sandwich estimate at the optimum from a Gauss-Newton Jacobian of
// forward finite-difference residuals (one run per parameter and simulator, a step of
// fd_step_fraction of the bound width towards the interior). With J_r the Jacobian of
// record r's residuals, w_r = 1/n_r, s_r^2 = RSS_r/n_r and the effective sample count
// n_eff,r = n_r (1 - rho_r)/(1 + rho_r) (rho_r the lag-1 autocorrelation of the
// residuals, as in effect_model_fit.h: DEM residuals are correlated in time),
//   A = sum_r w_r J_r^T J_r,   B = sum_r w_r^2 s_r^2 (n_r/n_eff,r) J_r^T J_r,
//   Cov(theta) = A^-1 B A^-1
// (for one record: s^2 (n/n_eff) (J^T J)^-1). A parameter at a bound gets the same
// curvature sigma, flagged: the minimum lies at or beyond the bound, so it is one-sided.
//
// Runs: each simulator is called at most once per override set (in-memory cache), and
// the budget counts calls: max_runs covers the search and the uncertainty runs.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "analysis/measured_data.h"
#include "analysis/physical_response.h"
#include "analysis/record.h"

namespace analysis {

struct CalibrationParameter {
  std::string name;  // catalogue name (a physical, continuous effect)
  double lower = 0.0, upper = 0.0;  // bounds, in the catalogue's unit
  double start = 0.0;               // where the search starts
  bool start_given = false;         // false: calibrate() starts from the scene's own value
};

// "NAME", "NAME=LO:HI" or "NAME=LO:HI:START". Default bounds: the catalogue range;
// default start: the model's value (model_value: the first scene's own value, 1 for a
// relative effect; the catalogue baseline without scene values), mid-range if outside.
// Throws std::invalid_argument naming the problem: unknown name (closest suggested),
// instrumental effect, a discrete choice (bucket_geometry), bounds outside the
// catalogue range or empty, start outside the bounds.
CalibrationParameter parse_calibration_parameter(std::string_view spec);

struct CalibrationRecord {
  std::string name;                      // for reports, e.g. the file name
  const MeasuredData* measured = nullptr;
  std::size_t simulator = 0;             // index into CalibrationProblem::simulators;
                                         // records sharing one share its runs
};

struct CalibrationProblem {
  std::vector<CalibrationRecord> records;
  std::vector<Simulator> simulators;     // called with the parameters' --set overrides
  // makes the runs of these (simulator, overrides) at once, before the simulators are called
  // for them (side by side, or on a cluster); empty: each run is made when called for
  std::function<void(const std::vector<std::pair<std::size_t, std::vector<std::string>>>&)> prepare_runs;
  // per simulator: its scene's values of the effects (app::scene_effect_values), so that a
  // relative effect (particle_size) multiplies that scene's own value; empty: baselines
  std::vector<std::vector<std::pair<std::string, double>>> scene_values;
  std::vector<CalibrationParameter> parameters;
};

struct CalibrationTrial {
  std::vector<double> values;            // per parameter
  double objective = 0.0;                // F, N^2
  std::vector<double> record_objective;  // per record: mean squared residual, N^2
  int new_runs = 0;                      // simulator calls it needed (0: all cached)
  std::string purpose;                   // "search" or "uncertainty"
};

struct CalibrationOptions {
  int max_runs = 12;                  // simulator calls in all, uncertainty runs included
  double xtol_fraction = 0.005;       // stop when a step is below this x the bound width
  double ftol_rel = 1e-6;             // or the objective changes by less (relative)
  double initial_step_fraction = 0.25;  // BOBYQA's first trust radius, x bound width
  double fd_step_fraction = 0.1;      // finite-difference step, x bound width
  double bound_fraction = 0.01;       // "at the bound" when within this x the width
  bool uncertainty = true;
  std::function<void(const CalibrationTrial&)> on_trial;  // progress
};

struct FittedParameter {
  std::string name, unit;
  double value = 0.0, start = 0.0, lower = 0.0, upper = 0.0;
  double sigma = std::numeric_limits<double>::quiet_NaN();  // NaN: not estimated
  bool at_lower = false, at_upper = false;
};

struct RecordFit {
  std::string name;
  std::size_t samples = 0;                   // grid samples
  double rmse_start_fx_N = 0.0, rmse_start_fz_N = 0.0;  // at the start values
  double rmse_fit_fx_N = 0.0, rmse_fit_fz_N = 0.0;      // at the fitted values
  double rho = 0.0;                          // lag-1 autocorrelation of the fitted residuals
  double effective_samples = 0.0;            // n_eff of the residuals (samples x components)
};

struct Calibration {
  std::vector<FittedParameter> parameters;
  std::vector<std::vector<double>> correlation;  // of the estimates; empty when not estimated
  std::vector<RecordFit> records;
  std::vector<CalibrationTrial> trials;          // in the order made
  std::size_t best_trial = 0;
  double objective_start = 0.0, objective = 0.0;  // N^2
  int runs = 0;                                   // simulator calls made
  int max_runs = 0;
  std::string algorithm = "NLopt LN_BOBYQA";
  std::string stop_reason;
  bool converged = false;                         // stopped by a tolerance, not the budget
  std::vector<std::string> notes;                // budget, bounds, identifiability
  std::vector<std::vector<std::string>> fitted_overrides;  // per simulator: the --set text per parameter
};

// Throws std::invalid_argument for an ill-posed problem (no records or parameters,
// a budget too small for the first run) and whatever a simulator throws.
Calibration calibrate(const CalibrationProblem& problem, const CalibrationOptions& options = {});

// "interface_friction = 28.3 +- 1.2 deg (at the lower bound), ..." for the terminal
std::string calibration_summary(const Calibration& calibration);

}  // namespace analysis
