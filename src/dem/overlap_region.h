// The contact point of an overlapping pair: the centroid of the overlap
// volume A ∩ B. Its boundary is made of the faces of A clipped to B and the
// faces of B clipped to A; cones from one boundary point over those polygons
// give the volume and centroid (divergence theorem). A face-to-face contact
// then gets the depth-weighted centre of the contact area, on the deeper side
// of a tilted face: the restoring torque of a cube on a plate. (The centroid
// of the vertices of A ∩ B does not do that: a face pressed in on all its
// corners keeps its vertex centroid in the middle whatever the tilt.)
#pragma once

#include "dem/common_plane.h"
#include "dem/world_faces.h"

namespace dem {

// n: the contact normal (A to B); top_a_m = max over A of x.n, bottom_b_m = min
// over B of x.n: only features inside the slab [bottom_b_m, top_a_m] (widened by
// tol_m) can belong to A ∩ B, so only those are clipped.
// Returns false if A ∩ B has no volume to round-off.
// fa, fb: the world face planes of a and b.
// how A ∩ B was found: one of the closed forms (cap, wedges); else A cut by B's planes
// (convex_cut.h), or, where that cut tangles on round-off, both bodies' faces clipped
// against each other's planes
enum class OverlapMethod { clipping, cap, wedges, cut };
struct OverlapIntegrals {
  double volume_m3 = 0.0;             // volume of A ∩ B
  Vec3 centroid_m = Vec3::Zero();     // its centroid
  double contact_area_m2 = 0.0;       // the part of its boundary facing +n, projected along n
  Vec3 area_centre_m = Vec3::Zero();  // the centroid of that area (not yet on the common plane)
  OverlapMethod method = OverlapMethod::clipping;
};
bool overlap_integrals(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b, const WorldFaces& fb,
                       const Vec3& n, double top_a_m, double bottom_b_m, double tol_m, OverlapIntegrals& out);

// The same; allow_cap = false always clips both bodies' faces (neither the closed
// forms are tried, the cap of a vertex, an edge or a face pressed through one face and
// the tetrahedron of two edges pressed across each other, nor the cut): the tests' reference.
bool overlap_integrals(const PlacedConvex& a, const WorldFaces& fa, const PlacedConvex& b, const WorldFaces& fb,
                       const Vec3& n, double top_a_m, double bottom_b_m, double tol_m, bool allow_cap,
                       OverlapIntegrals& out);

}  // namespace dem
