// Support mapping of a vertex set: the vertex farthest along a direction.
// Inline because every contact query evaluates it many times on <= 32 vertices.
#pragma once

#include <span>

#include "dem/types.h"

namespace dem {

// index of the vertex maximising x.n (the first one on ties, for determinism); height_m = its x.n
inline int support_index(std::span<const Vec3> vertices, const Vec3& n, double& height_m) {
  int best = 0;
  double h = vertices[0].dot(n);
  for (int i = 1; i < static_cast<int>(vertices.size()); ++i) {
    const double d = vertices[i].dot(n);
    if (d > h) {
      h = d;
      best = i;
    }
  }
  height_m = h;
  return best;
}

}  // namespace dem
