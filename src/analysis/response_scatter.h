// How far a physical parameter's fit moves with the pile its response was learnt on.
//
// A physical candidate's response is probed on K piles and the model uses their mean
// (physical_response.h: mean_response). The measurement's own pile responds in its own way
// too: on the fine small dig, 25 deg of bucket friction instead of 35 changed the
// penetration's fx by +66, +30 and -54 N on three piles, where the friction's systematic part
// is a fraction of that. One pile's response fitted a hidden 21.8 deg as 29.2 +- 2.7 deg:
// the sigma counted the chaos of the measurement, not that of the response.
//
// So the fit is repeated with each pile's response alone in place of the mean (with the plain
// score: one pile's chaos, taken out of it as the mean's is (effect_model_fit.h), scattered those
// fits so widely that no friction within the whole range could be told on one record of the small
// dig, where twenty null records' fits had an RMS of half their sigma); the spread
// of those K values is how far one pile's response moves the estimate. The measurement's
// pile strays from the mean as one more pile does: the band that holds one more pile's
// value as often as +-2 sigma hold a Gaussian draw is t(K-1) sqrt(1 + 1/K) std wide each
// side (prediction_band.h), and half of it is added (in quadrature) to the parameter's
// sigma: 2.6 std for three piles. A measurement that is the mean of M records on M piles
// strays as that mean does: sqrt(1/M + 1/K) in place of sqrt(1 + 1/K) (measured_piles).
// (sqrt(1 + 1/K) std alone covered a hidden value in 31 of
// 40 trials within 2 sigma, as Student's t with 2 degrees of freedom predicts: test
// ResponseScatter.*.) Needs K >= 2.
//
// An effect whose probes make other grains (effect_catalogue.h: other_grains, particle_size)
// has no pile of its own to respond on: each pile's "response" is a probe run against the runs'
// mean, mostly that probe pile's chaos, and a fit to one of them alone says little (on
// small-dig-through the five piles' fits were 0.77-1.17 for a mean-response fit of 0.71, all on
// the same side: the fit is not linear in the response). What is uncertain is the mean response
// itself: its standard error by the delete-one jackknife over the piles (the fit with the mean of
// the other K - 1 piles' responses), times half of t(K-1) at 2 sigma's coverage. The measured
// records' own chaos is in the fit's sigma already.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/effect_model_fit.h"
#include "analysis/physical_response.h"

namespace analysis {

using PileResponses = std::map<std::string, std::vector<PhysicalResponse>>;  // per effect, one per pile

// the response scatter of each physical parameter of fit_effect_model(context, effects)
// that has responses on two or more piles, by name
std::vector<std::pair<std::string, double>> response_scatter(const ModelContext& context,
                                                             const std::vector<std::string>& effects,
                                                             const PileResponses& piles,
                                                             std::size_t measured_piles = 1);

// fit's parameters with their sigmas widened by that scatter, in quadrature
void add_response_scatter(ModelFit& fit, const ModelContext& context, const std::vector<std::string>& effects,
                          const PileResponses& piles, std::size_t measured_piles = 1);

}  // namespace analysis
