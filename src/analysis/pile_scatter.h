// How far a fitted parameter moves from pile to pile, measured on the replicates themselves.
//
// A fit's own sigma (effect_model_fit.h) models the residuals as noise with a lag-1
// correlation. A pile's chaos is not that: a pile that holds more gravel stays above the
// others for the whole dig, a level shift worth one sample, and a gain or an offset fitted
// to it takes that shift for an effect. Measured on the real small dig: the truth pile
// (seed 11) with no gain at all fits a gain of 1.20 +- 0.07.
//
// So each replicate in turn plays the measurement, against the mean of the others, and
// the same model is fitted to it: those values scatter as the estimate would if the
// measurement were one more pile with no effect. Their RMS about the baseline value,
// scaled from "one of n against n - 1" to "one more against n" by
// sqrt((1 + 1/n) / (1 + 1/(n - 1))) (to "the mean of K more against n", a measurement of K
// records, by sqrt((1/K + 1/n) / (1 + 1/(n - 1)))), is the pile scatter; a parameter's sigma becomes the
// larger of its fit's and that. Needs 3 or more replicates (else left alone). No runs are
// spent: the physical responses are those already simulated.
//
// A series of K >= 3 records (aligned_comparison.h: measured_series) holds K more piles: each
// record against the mean of the others shows their scatter with the rig's effects cancelled
// (a gain, an offset or a lag common to the records), so for the parameters of instrumental
// effects the records' leave-one-out values count with the replicates', per pile (n + K
// piles). Measured on the small dig: ten truth piles lag ten baselines by 0.096 s, a lag the
// baselines' scatter alone put at 4 sigma (every record alone: 0-0.3 s); pooled, 2.6 sigma.
// A physical parameter is read through the response at the model's value, which the
// records' effect has moved away from: it keeps the replicates' scatter alone. A rig whose
// effect drifts from record to record (an offset that wanders) widens the scatter: the mean
// effect is then named with the larger sigma, the conservative side.
#pragma once

#include <string>
#include <vector>

#include "analysis/aligned_comparison.h"
#include "analysis/effect_model_fit.h"

namespace analysis {

// the pile scatter of each parameter of fit_effect_model(context, effects), by name (empty
// with fewer than 3 replicates)
std::vector<std::pair<std::string, double>> pile_scatter(const AlignedComparison& aligned, const ModelContext& context,
                                                         const std::vector<std::string>& effects);

// fit_effect_model with every parameter's sigma raised to at least its pile scatter
ModelFit fit_with_pile_scatter(const AlignedComparison& aligned, const ModelContext& context,
                               const std::vector<std::string>& effects);

}  // namespace analysis
