// How far a fitted parameter moves from pile to pile, measured on the replicates themselves.
//
// A fit's own sigma (effect_model_fit.h) models the residuals as noise with a lag-1
// correlation. A pile's chaos is not that: a pile that holds more gravel stays above the
// others for the whole dig, a level shift worth one sample, and a gain or an offset fitted
// to it takes that shift for an effect. Measured on the real small dig: the truth pile
// (seed 11) with no gain at all fits a gain of 1.20 +- 0.07.
//
// So the replicates in turn play the measurement, against the mean of the others, and the
// same model is fitted to them: those values scatter as the estimate would if the measurement
// were one more pile with no effect. Everything the fit learns from the replicates is learnt
// from the others alone: the centre, and the sample weights (sample_weights.h). Weights learnt
// from every replicate trust the samples where the left-out pile agrees with the rest, and a
// lag read off such samples scatters a third as much as one more pile's (test
// PileScatter.AWeightedLagOfOneMorePile...).
//
// The measurement may be the mean of K records (a series): a pseudo-measurement is then the
// mean of as many replicates as the rest can spare (min(K, n/2), every such group up to 64,
// else 64 drawn with a fixed seed). The squared distances from the model's value, scaled from
// "m against n - m" to one pile by 1/(1/m + 1/(n - m)), and from one pile to "the mean of K
// more against n" by (1/K + 1/n), give the pile scatter; a parameter's sigma becomes the
// larger of its fit's and that. A lag fitted at its bound (never named) counts in none. Needs 3
// or more replicates (else left alone). No runs are spent: the physical responses are those
// already simulated.
//
// A physical parameter is read through a response learnt on the first replicates' piles (the
// probe piles), which carries their chaos: played as the measurement, such a pile fits near
// the model's value. Its scatter is measured on the piles that taught no response (when 3 or
// more did not). On the small dig's series (ten baselines, five probe piles) the bucket
// friction's pile scatter is 4.6 deg measured so, 2.1 deg on every replicate.
//
// A series of K >= 3 records (aligned_comparison.h: measured_series) holds K more piles: each
// half of them against the mean of the others shows their scatter with the rig's effects
// cancelled (a gain, an offset or a lag common to the records), so for the parameters of
// instrumental effects the records' values count with the replicates', per pile (n + K
// piles). A physical parameter is read through the response at the model's value, which the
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
// with fewer than 3 replicates); the physical responses were learnt on the piles of the first
// `response_piles` replicates
std::vector<std::pair<std::string, double>> pile_scatter(const AlignedComparison& aligned, const ModelContext& context,
                                                         const std::vector<std::string>& effects,
                                                         std::size_t response_piles = 0);

// fit_effect_model with every parameter's sigma raised to at least its pile scatter
ModelFit fit_with_pile_scatter(const AlignedComparison& aligned, const ModelContext& context,
                               const std::vector<std::string>& effects, std::size_t response_piles = 0);

}  // namespace analysis
