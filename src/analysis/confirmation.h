// Confirmation of a named effect on piles the fit never saw (docs/analysis.md, step 8).
//
// A fit learns its parameters on the baseline runs and the probe piles; their chaos is
// partly what the fit explains. To be named, an effect, with its parameters fixed at the
// fitted values, must on other piles (a) lower the error of the phase and component it
// was named for and (b) make no phase's error of any component worse beyond those piles'
// scatter. Each pile gives a pair of predictions: the model without the effect and with
// it (both of that pile's run, so that the pile's own chaos cancels in their difference).
// Per cell (the whole record and each phase, each component) the pile's change of RMSE
// against the measurement is d_k = RMSE(with) - RMSE(without); its mean over the K piles
// and standard error sd(d)/sqrt(K) say whether the effect helps or harms there. "Worse
// beyond the scatter": the mean change exceeds twice its standard error, 5 % of the error
// and the cell's scatter, one more pile's spread plus the noise (RMS over the cell of the
// replicates' chaos profile): an error that grows by less than a pile's own spread is not
// evidence against the effect (a true gain scales the approach's small residual as well).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/effect_model_fit.h"
#include "analysis/phases.h"
#include "analysis/record.h"
#include "analysis/sample_weights.h"

namespace analysis {

// one pile the fit did not see: the model's prediction there without and with the effect
struct PilePredictions {
  Record without;
  Record with;
};

struct ConfirmationOptions {
  // a cell is worse when its mean change exceeds this many standard errors of the change
  // (paired over the piles) and floor_fraction of its error without the effect: a real
  // effect may cost a quiet cell a fraction of a newton on every pile alike
  double worse_sigmas = 2.0;
  double floor_fraction = 0.05;
};

struct ConfirmedCell {
  std::optional<Phase> phase;  // empty: the whole record
  Component component = Component::vertical;
  double rmse_without_N = 0.0;  // mean over the piles
  double rmse_with_N = 0.0;
  double change_sigma_N = 0.0;  // standard error of the mean change (0 for one pile)
  double scatter_N = 0.0;       // one more pile's spread plus the noise, RMS over the cell
  bool worse = false;
  double change_N() const { return rmse_with_N - rmse_without_N; }
};

struct Confirmation {
  std::string effect;  // the effect confirmed against the model before it
  std::string term;    // its model term (sensor_offset: all cells, or one: sensor_offset.fz)
  std::string method;  // how the piles were obtained, for the report
  std::size_t piles = 0;
  std::vector<ConfirmedCell> cells;
  bool lowers_named_error = false;  // (a) for the named cell
  bool confirmed = false;           // (a) and no cell worse (b)
  std::string reason;               // why not, when not confirmed
};

// The cells' changes over the piles; `named_phase`/`named_component`: the cell the effect
// was named for; `chaos`: the replicates' per-sample variance (sample_weights.h), on the
// measured grid. Throws std::invalid_argument without piles.
Confirmation confirm_on_piles(const Record& measured, const std::vector<PilePredictions>& piles,
                              const PhaseSegmentation& phases, const ChaosProfile& chaos,
                              std::optional<Phase> named_phase, Component named_component,
                              const ConfirmationOptions& options = {});

// The instrumental terms of a fit (time_lag, sensor_gain, sensor_offset[.c]) applied with their
// fitted values to a record, in the model's order: gain * record(t - lag) + offset
Record with_instrumental_terms(const Record& record, const ModelFit& fit);

}  // namespace analysis
