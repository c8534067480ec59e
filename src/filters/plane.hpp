// A plane through `origin` with normal `normal` (need not be unit length), shared by slice
// and clip. distance() is the signed distance, positive on the side the normal points to.
// NOTE for clip.hpp: use this Plane (do not define another).
#pragma once

#include "core/error.hpp"
#include "core/math.hpp"

namespace strata::filters {

struct Plane {
  Vec3d origin{0, 0, 0};
  Vec3d normal{0, 0, 1};

  /// Throws strata::Error for a zero normal.
  Plane unit() const {
    const double len = length(normal);
    if (!(len > 0)) fail("plane normal ({}, {}, {}) has zero length", normal.x, normal.y, normal.z);
    return {origin, normal / len};
  }
  double distance(const Vec3d& p) const { return dot(p - origin, normal); }
};

}  // namespace strata::filters
