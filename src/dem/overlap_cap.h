// The overlap of two convex bodies as a volume: the part of one body past the
// other's support plane (a "cap"), with its volume, centroid and cross-section.
//
// The normal force is a Winkler foundation on the overlap: a pressure proportional
// to the local penetration, F = k_w V, acting at the cap's centroid. That is the
// gradient of the elastic energy (k_w/2) * integral of depth^2 over the contact
// area, so the law is conservative: a face contact resists tilting smoothly and a
// tilted or sheared face can neither pump energy nor flutter (see docs/contact-law.md).
#pragma once

#include "dem/common_plane.h"

namespace dem {

struct CapIntegrals {
  double volume_m3 = 0.0;
  Vec3 centroid_m = Vec3::Zero();
  double section_area_m2 = 0.0;  // area of the cut (the contact patch), m^2
};

// the part of x where x.u >= level_m (u unit)
CapIntegrals convex_cap(const PlacedConvex& x, const Vec3& u, double level_m);

struct ContactPatch {
  double volume_m3 = 0.0;        // overlap volume (the smaller of the two caps)
  Vec3 point_m = Vec3::Zero();   // its centroid, on the common plane
  double area_m2 = 0.0;          // cross-section of that cap at the support plane
};

// overlap of A and B along n (A to B): top_a_m = max over A of x.n, bottom_b_m =
// min over B of x.n; they overlap when top_a_m > bottom_b_m. The true overlap
// A∩B lies in both caps (A past B's lowest plane, B past A's highest); the smaller
// is exact for a body against a larger face and an upper bound otherwise.
ContactPatch contact_patch(const PlacedConvex& a, const PlacedConvex& b, const Vec3& n, double top_a_m,
                           double bottom_b_m);

}  // namespace dem
