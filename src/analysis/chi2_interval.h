// The uncertainty of a one-parameter fit read off its chi-square curve: the half-width of
// the interval where chi2 lies within `level` (1: one sigma) of its minimum. Unlike the
// curvature at the minimum it holds for a curve that is not a parabola: a profile learnt
// from a few probe runs is a piecewise quadratic whose pieces meet with a kink, and a
// minimum that sits on the kink has a curvature that says nothing of the spread.
#pragma once

#include <functional>

namespace analysis {

// chi2 over [min, max], minimal at `value`: the first crossing of chi2(value) + level on
// each side (a scan of `steps` over the range, then bisection); a side that does not cross
// within the range ends at the range's edge. +infinity when neither side crosses.
double chi2_interval_half_width(const std::function<double(double)>& chi2, double value, double min, double max,
                                double level = 1.0, int steps = 120);

}  // namespace analysis
