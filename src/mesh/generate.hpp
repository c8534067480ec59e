// Mesh generators: boxes of any cell shape, TERRA's shell, and the gridlib spheres case.
#pragma once

#include <cstdint>
#include <string_view>

#include "mesh/mesh.hpp"

namespace strata::mesh {

enum class BoxShape { Tet, Hex, Wedge, Pyramid, Mixed };

/// Parses "tet", "hex", "wedge", "pyramid" or "mixed".
BoxShape box_shape_from_name(std::string_view name);

struct BoxOptions {
  BoxShape shape = BoxShape::Tet;
  int n = 10;                 ///< cubes per axis before splitting, over the unit cube
  double jitter = 0;          ///< interior points move up to jitter * spacing per axis (keep < 0.25)
  int tets_per_hex = 5;       ///< 5 (alternating, like vtkDataSetTriangleFilter) or 6 (Kuhn)
  std::uint64_t seed = 1;     ///< for the jitter
  bool double_points = false; ///< Float64 instead of Float32 coordinates
};

/// The unit cube cut into n^3 cubes, each kept as a hexahedron or split conformingly:
///  tet      5 (or 6) tetrahedra per cube;
///  wedge    2 prisms per cube (split along the same xy diagonal everywhere);
///  pyramid  6 pyramids per cube around an added centre point;
///  mixed    hexahedra for x < 1/3, tetrahedra (with pyramids where they meet other
///           shapes) in the middle third, prisms for x >= 2/3.
/// Point fields: `gauss` (gauss_field) and `distance` (to the cube's centre).
Mesh generate_box(const BoxOptions& options);

/// A ShellGrid with the point fields `temperature` (mantle_temperature) and `radius`.
Mesh generate_shell(int mt, int nr, double r_inner = 0.55, double r_outer = 1.0);

/// The gridlib heat-dissipation case: a tetrahedral unit box (n cubes per axis, 6 tets each)
/// around three spheres, with the cell field `material` (0 outside, 1..3 in sphere k) and
/// the point field `distance` to the nearest sphere surface (negative inside).
Mesh generate_spheres(int n);

}  // namespace strata::mesh
