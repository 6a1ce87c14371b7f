// The largest stable time step of the explicit step with the contact law of
// docs/contact-law.md.
//
// With the Winkler normal force (F = k_w V, k_w = KN / d^2) the stiffest contact
// is a whole face pressed flat: dF/d(depth) = k_w * face area. A vertex or edge
// contact is softer (its patch grows from zero). For two equal particles of mass m
// on their largest faces the critical step is 2 sqrt((m/2) / (KN A_face / d^2)):
// for 10 mm square pyramids (base 2.41 d^2, the largest face of the six prototypes)
// 1.24e-4 s at KN = 1.3e5 N/m and 2400 kg/m^3, for cubes 1.92e-4 s. The paper's
// dt = 1.216e-4 s is 98 % of it: at the limit once damped (damped_step_factor).
#pragma once

#include "dem/model.h"

namespace dem {

// critical step (s) for a pair of the smallest particles (size min_size_m) of the
// worst prototype, at the stiffest contact parameters of the model
double critical_time_step_s(const Model& model, double min_size_m);

// The leapfrog's limit shrinks under a dashpot: a spring of natural frequency w damped at
// the ratio beta is stable for w dt < 2 (sqrt(1 + beta^2) - beta), so 0.98 of the
// undamped step at beta = 0.02, 0.905 at 0.1, 0.744 at 0.3.
double damped_step_factor(double damping_ratio);

// critical_time_step_s times damped_step_factor of the model's largest damping ratio: the
// largest step the start-up check accepts
double stable_time_step_s(const Model& model, double min_size_m);

// area of the largest face of a shape (same units squared)
double largest_face_area(const ConvexPolyhedron& shape);

}  // namespace dem
