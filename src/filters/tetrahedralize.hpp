// Splitting any 3D cell into tetrahedra so that neighbouring cells agree on shared faces.
//
// A quadrilateral face is cut along the diagonal through its vertex with the smallest
// global point id, a rule both cells sharing the face apply identically (Dompierre et al.,
// "How to subdivide pyramids, prisms and hexahedra into tetrahedra"). With it a pyramid
// becomes 2 tetrahedra and a prism 3, with no new points; a hexahedron becomes 12
// tetrahedra around its centre (local index 8), which never lies on a face. Contouring the
// tetrahedra then gives surfaces that are watertight across cells of any shapes.
#pragma once

#include <array>
#include <cstdint>

#include "mesh/cell.hpp"

namespace strata::filters {

/// Local vertex index standing for the cell's centre (the average of its vertices).
inline constexpr std::uint8_t kCellCenter = 8;

struct Tetrahedra {
  int count = 0;
  std::array<std::array<std::uint8_t, 4>, 12> tets{};
};

/// The tetrahedra of a 3D cell in local vertex indices (kCellCenter for the centre).
/// Orientation is not normalised: callers that care orient by geometry.
void tetrahedralize(const mesh::CellIds& cell, Tetrahedra& out);

}  // namespace strata::filters
