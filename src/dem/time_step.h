// The largest stable time step of the explicit step with the contact law of
// docs/contact-law.md.
//
// With the Winkler normal force (F = k_w V, k_w = KN / d^2) the stiffest contact
// is a whole face pressed flat: dF/d(depth) = k_w * face area. A vertex or edge
// contact is softer (its patch grows from zero). For two equal particles of mass m
// on their largest faces the critical step is 2 sqrt((m/2) / (KN A_face / d^2)):
// for 10 mm tetrahedra (largest face 1.80 d^2) 1.43e-4 s at KN = 1.3e5 N/m, for
// cubes 1.92e-4 s. The paper's dt = 1.216e-4 s is then 85 % of the limit for 10 mm
// particles of the six prototypes.
#pragma once

#include "dem/model.h"

namespace dem {

// critical step (s) for a pair of the smallest particles (size min_size_m) of the
// worst prototype, at the stiffest contact parameters of the model
double critical_time_step_s(const Model& model, double min_size_m);

// area of the largest face of a shape (same units squared)
double largest_face_area(const ConvexPolyhedron& shape);

}  // namespace dem
