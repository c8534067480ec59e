#include "mesh/uniform_grid.hpp"

#include "core/error.hpp"

namespace strata::mesh {

UniformGrid::UniformGrid(const Vec3d& origin, const Vec3d& spacing, const std::array<std::int64_t, 3>& dims)
    : origin_(origin), spacing_(spacing), dims_(dims) {
  for (int a = 0; a < 3; ++a) {
    if (dims[a] < 2) fail("uniform grid: dimension {} has {} points (need at least 2)", a, dims[a]);
    if (!(spacing[a] > 0)) fail("uniform grid: spacing {} is {} (must be positive)", a, spacing[a]);
  }
  if (dims[0] > (1 << 20) || dims[1] > (1 << 20) || dims[2] > (1 << 20))
    fail("uniform grid: {}x{}x{} points is too large", dims[0], dims[1], dims[2]);
}

}  // namespace strata::mesh
