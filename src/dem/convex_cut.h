// A convex polyhedron cut down by half-spaces, one plane at a time, keeping its
// topology: the overlap A ∩ B of a pair that no closed form fits (overlap_region.h)
// is A cut by the planes of B's faces near the contact.
//
// Each cut keeps the side normal . x - offset <= 0 and closes the body with a new
// face through the points where the cut edges cross the plane. An edge's crossing
// is computed once per cut (from its lower-numbered end), so the two faces that
// share the edge, and the new face, hold the same point to the bit; the new face's
// boundary is the chain of the cut faces' new edges, each walked backwards (the new
// face is on the other side of them), so it comes out counter-clockwise seen from
// outside like every other face, with no sorting. The faces and vertices are kept as
// bit sets, so that a cut touches only the faces it crosses.
//
// Clipping the faces of A and of B against each other's planes (the other way to get
// A ∩ B, kept as the tests' reference) clips both bodies' faces and computes each
// crossing once for every face that meets it; here only A's faces are cut, and B's
// appear as the new faces.
#pragma once

#include <cstdint>

#include "dem/common_plane.h"

namespace dem {

class ConvexCut {
 public:
  static constexpr int kMaxVertices = 64;  // the body's and the crossings of every cut
  static constexpr int kMaxFaces = 64;
  static constexpr int kMaxFaceSize = 16;

  // starts as the placed body x (its world vertices and faces)
  explicit ConvexCut(const PlacedConvex& x);

  enum class Result {
    kCut,       // the body is the part on the inner side (or unchanged: nothing was outside)
    kEmpty,     // nothing is left
    kOverflow,  // more vertices, faces or face corners than the fixed storage holds
    kTangled,   // a face crossed the plane more than once, or the new face did not close
                // (round-off on a face lying in the plane)
  };
  // After anything but kCut the body is not to be used.
  Result cut(const Vec3& normal, double offset_m);

  int face_slots() const { return face_slots_; }
  // face slot f: 0 if cut away, else its vertices' count; they run counter-clockwise
  // seen from outside
  int face_size(int f) const { return size_[f]; }
  const Vec3& face_vertex(int f, int k) const { return position_[corner_[f][k]]; }

 private:
  Vec3 position_[kMaxVertices];
  int vertex_count_ = 0;
  std::uint64_t live_ = 0;  // the vertices still on a face (cut-away ones keep their slots)
  int face_slots_ = 0;
  int size_[kMaxFaces];
  std::uint64_t face_mask_[kMaxFaces];  // per face: its vertices
  int corner_[kMaxFaces][kMaxFaceSize];
};

}  // namespace dem
