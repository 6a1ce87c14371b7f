// The largest stable time step of an explicit step with linear contact springs.
//
// A contact at a vertex far from the centroid couples translation and rotation:
// the effective mass at that point is 1 / (1/m + r^2/I_min), with r the bounding
// radius and I_min the smallest principal moment. For a tetrahedron this is m/8.5,
// so the paper's estimate 2 sqrt(m/KN) (translation only) is ~4x too optimistic:
// two 10 mm tetrahedra touching tip to tip need dt < 6.6e-5 s at KN = 1.3e5 N/m.
#pragma once

#include "dem/model.h"

namespace dem {

// critical step (s) for a pair of the smallest particles (size min_size_m) of the
// worst prototype, at the stiffest contact parameters of the model
double critical_time_step_s(const Model& model, double min_size_m);

}  // namespace dem
