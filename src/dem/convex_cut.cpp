#include "dem/convex_cut.h"

#include <algorithm>
#include <bit>

#include "dem/shape_topology.h"

namespace dem {

ConvexCut::ConvexCut(const PlacedConvex& x) {
  const auto v = x.world_vertices;
  const ShapeTopology& topo = x.shape->topology();
  const int faces = static_cast<int>(topo.face_begin.size()) - 1;
  if (static_cast<int>(v.size()) > kMaxVertices || faces > kMaxFaces) {
    face_slots_ = -1;  // cut() reports the overflow
    return;
  }
  vertex_count_ = static_cast<int>(v.size());
  std::copy(v.begin(), v.end(), position_);
  live_ = vertex_count_ == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << vertex_count_) - 1;
  face_slots_ = faces;
  for (int f = 0; f < faces; ++f) {
    const int size = topo.face_begin[f + 1] - topo.face_begin[f];
    if (size > kMaxFaceSize) {
      face_slots_ = -1;
      return;
    }
    size_[f] = size;
    face_mask_[f] = topo.face_vertex_mask[static_cast<size_t>(f)];
    std::copy_n(topo.face_vertex.data() + topo.face_begin[f], size, corner_[f]);
  }
}

ConvexCut::Result ConvexCut::cut(const Vec3& normal, double offset_m) {
  if (face_slots_ < 0) return Result::kOverflow;
  double d[kMaxVertices];
  std::uint64_t outside = 0;
  for (std::uint64_t bits = live_; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    d[i] = normal.dot(position_[i]) - offset_m;
    outside |= std::uint64_t{d[i] > 0.0} << i;
  }
  if (outside == 0) return Result::kCut;
  if (outside == live_) return Result::kEmpty;

  // the crossings of this cut, by edge (lo < hi): each is met by the two faces of its edge
  constexpr int kMaxCrossings = 32;
  int entering_at[kMaxVertices];  // per crossing of this cut, the cut face that enters there
  int crossing_lo[kMaxCrossings], crossing_hi[kMaxCrossings], crossing_id[kMaxCrossings];
  int crossings = 0;
  auto crossing = [&](int i, int j) {
    const int lo = std::min(i, j), hi = std::max(i, j);
    for (int k = 0; k < crossings; ++k)
      if (crossing_lo[k] == lo && crossing_hi[k] == hi) return crossing_id[k];
    if (vertex_count_ == kMaxVertices || crossings == kMaxCrossings) return -1;
    position_[vertex_count_] = position_[lo] + (d[lo] / (d[lo] - d[hi])) * (position_[hi] - position_[lo]);
    crossing_lo[crossings] = lo, crossing_hi[crossings] = hi, crossing_id[crossings] = vertex_count_;
    entering_at[vertex_count_] = -1;
    ++crossings;
    return vertex_count_++;
  };

  // per cut face: where its boundary enters the kept side and where it leaves it
  int enter[kMaxFaces], leave[kMaxFaces];
  int cut_faces = 0;
  std::uint64_t added = 0;  // the crossings
  for (int f = 0; f < face_slots_; ++f) {
    if (size_[f] == 0 || (face_mask_[f] & outside) == 0) continue;  // gone, or kept whole
    if ((face_mask_[f] & ~outside) == 0) {  // cut away
      size_[f] = 0;
      continue;
    }
    const int size = size_[f];
    int kept[kMaxFaceSize + 1];
    int m = 0, enters = 0, leaves = 0;
    for (int q = 0; q < size; ++q) {
      const int i = corner_[f][q], j = corner_[f][q + 1 == size ? 0 : q + 1];
      const bool i_in = ((outside >> i) & 1) == 0, j_in = ((outside >> j) & 1) == 0;
      if (i_in) kept[m++] = i;
      if (i_in == j_in) continue;
      const int x = crossing(i, j);
      if (x < 0 || m == kMaxFaceSize + 1) return Result::kOverflow;
      kept[m++] = x;
      added |= std::uint64_t{1} << x;
      if (i_in) {
        leave[cut_faces] = x, ++leaves;
      } else {
        enter[cut_faces] = x, ++enters;
      }
    }
    if (enters != 1 || leaves != 1) return Result::kTangled;
    if (m > kMaxFaceSize) return Result::kOverflow;
    entering_at[enter[cut_faces]] = cut_faces;
    face_mask_[f] = (face_mask_[f] & ~outside) | std::uint64_t{1} << enter[cut_faces] | std::uint64_t{1} << leave[cut_faces];
    ++cut_faces;
    size_[f] = m;
    std::copy_n(kept, m, corner_[f]);
  }
  // the new face: each cut face's new edge walked backwards, from where the face enters
  // the kept side to where it leaves; where one face leaves, the next one enters
  if (cut_faces < 3) return Result::kTangled;
  if (cut_faces > kMaxFaceSize || face_slots_ == kMaxFaces) return Result::kOverflow;
  const int g = face_slots_++;
  int k = 0;
  for (int n = 0; n < cut_faces; ++n) {
    corner_[g][n] = enter[k];
    const int next = entering_at[leave[k]];
    // one ring through every cut face, back at the first one last: anything else is round-off
    if (next < 0 || next >= cut_faces || enter[next] != leave[k] || (next == 0) != (n + 1 == cut_faces))
      return Result::kTangled;
    k = next;
  }
  size_[g] = cut_faces;
  face_mask_[g] = added;
  live_ = (live_ & ~outside) | added;
  return Result::kCut;
}

}  // namespace dem
