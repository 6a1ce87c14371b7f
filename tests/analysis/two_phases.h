// Ten samples at 1 Hz in two phases of five (penetration, then rotate and lift): the
// segmentation of the hand-computed metric and confirmation cases.
#pragma once

#include "analysis/phases.h"

namespace analysis::testing {

inline PhaseSegmentation two_phases() {
  PhaseSegmentation p;
  p.labels.assign(5, Phase::penetration);
  p.labels.resize(10, Phase::rotate_and_lift);
  p.intervals = {{Phase::penetration, 0, 5, 0.0, 4.0}, {Phase::rotate_and_lift, 5, 10, 5.0, 9.0}};
  return p;
}

}  // namespace analysis::testing
