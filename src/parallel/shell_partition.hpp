// The icosahedral shell partitioned by its own structure, as TERRA decomposes it: lateral
// parts along the diamonds times radial slabs of layers, with no graph.
//
// Lateral parts: 1, 2, 5 or 10 parts take whole diamonds (2: the northern and southern five;
// 5: each northern diamond with the southern one below it, which shares its lower edge; 10:
// one diamond each); any other count cuts the diamond-major order of the lateral triangles
// into equal runs. Radial slabs: the layers split evenly. Of the factorisations
// parts = lateral x radial, the one with the fewest interface faces among those balanced to
// within 1.05 wins (the best balanced one if none is); the result only depends on the grid
// and the part count.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/shell_grid.hpp"
#include "parallel/partition.hpp"

namespace strata::parallel {

struct ShellLayout {
  int lateral = 1, radial = 1;
  std::int64_t interface_faces = 0;  ///< faces between cells of different parts
  double imbalance = 1;              ///< with one unit of weight per cell
};

/// The lateral part of every lateral triangle, for `lateral` parts.
std::vector<std::int32_t> shell_lateral_parts(const mesh::ShellGrid& grid, int lateral);

/// The factorisation the shell partition uses for `parts` parts.
ShellLayout choose_shell_layout(const mesh::ShellGrid& grid, int parts);

/// Cell (triangle t, layer l) goes to part lateral_part(t) * radial + slab(l).
Partition partition_shell(const mesh::ShellGrid& grid, int parts);

}  // namespace strata::parallel
