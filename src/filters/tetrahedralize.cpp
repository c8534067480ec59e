#include "filters/tetrahedralize.hpp"

#include <algorithm>

namespace strata::filters {
namespace {

using mesh::CellShape;

void add(Tetrahedra& out, std::uint8_t a, std::uint8_t b, std::uint8_t c, std::uint8_t d) {
  out.tets[out.count++] = {a, b, c, d};
}

// True when quad (a, b, c, d) is cut along a-c (else along b-d).
bool cut_through_ac(const mesh::CellIds& cell, std::uint8_t a, std::uint8_t b, std::uint8_t c, std::uint8_t d) {
  const auto& id = cell.ids;
  return std::min(id[a], id[c]) < std::min(id[b], id[d]);
}

// Pyramid on quad (a, b, c, d) with apex e, as two tetrahedra.
void split_pyramid(const mesh::CellIds& cell, std::uint8_t a, std::uint8_t b, std::uint8_t c, std::uint8_t d,
                   std::uint8_t e, Tetrahedra& out) {
  if (cut_through_ac(cell, a, b, c, d)) {
    add(out, a, b, c, e);
    add(out, a, c, d, e);
  } else {
    add(out, a, b, d, e);
    add(out, b, c, d, e);
  }
}

// Rotations of a VTK wedge that bring each vertex to position 0 while keeping triangles
// (0,1,2) / (3,4,5) and vertical edges (0,3), (1,4), (2,5).
constexpr std::array<std::array<std::uint8_t, 6>, 6> kWedgeRotation = {{
    {0, 1, 2, 3, 4, 5},
    {1, 2, 0, 4, 5, 3},
    {2, 0, 1, 5, 3, 4},
    {3, 4, 5, 0, 1, 2},
    {4, 5, 3, 1, 2, 0},
    {5, 3, 4, 2, 0, 1},
}};

void split_wedge(const mesh::CellIds& cell, Tetrahedra& out) {
  // With the smallest vertex at position 0, both quads through it are cut through it, so
  // the tetrahedron (0, 3, 4, 5) comes off and leaves the pyramid (1, 2, 5, 4; 0).
  const auto m = static_cast<int>(std::min_element(cell.ids.begin(), cell.ids.begin() + 6) - cell.ids.begin());
  const auto& r = kWedgeRotation[m];
  add(out, r[0], r[3], r[4], r[5]);
  split_pyramid(cell, r[1], r[2], r[5], r[4], r[0], out);
}

void split_hexahedron(const mesh::CellIds& cell, Tetrahedra& out) {
  const auto& hex = mesh::shape_info(CellShape::Hexahedron);
  for (int f = 0; f < 6; ++f) {
    const auto& v = hex.faces[f].vertices;
    split_pyramid(cell, v[0], v[1], v[2], v[3], kCellCenter, out);
  }
}

}  // namespace

void tetrahedralize(const mesh::CellIds& cell, Tetrahedra& out) {
  out.count = 0;
  switch (cell.shape) {
    case CellShape::Tetra: add(out, 0, 1, 2, 3); return;
    case CellShape::Pyramid: split_pyramid(cell, 0, 1, 2, 3, 4, out); return;
    case CellShape::Wedge: split_wedge(cell, out); return;
    case CellShape::Hexahedron: split_hexahedron(cell, out); return;
    case CellShape::Octahedron:
      for (const auto& t : mesh::octahedron_tetrahedra) add(out, t[0], t[1], t[2], t[3]);
      return;
    default: return;  // not a volume cell
  }
}

}  // namespace strata::filters
