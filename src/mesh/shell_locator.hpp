// ShellLocator: O(1) point location in a ShellGrid by index arithmetic alone.
//
// A shell cell is the prism between radii r_l and r_l+1 over a lateral triangle whose three
// vertices are unit vectors u0, u1, u2 (shell_grid.hpp). Its VTK wedge map is
//   x(w, zeta) = ((1 - zeta) r_l + zeta r_l+1) * (w0 u0 + w1 u1 + w2 u2),
// so the cell holding x is found in three steps, none of which searches:
//  1. the icosahedral face: the ray from the centre through x leaves the icosahedron through
//     the face whose normal is most aligned with x (20 dot products);
//  2. the lattice triangle: the lattice points of a diamond are the normalized points of a
//     regular lattice on its two flat faces, so the ray meets the face at barycentric
//     coordinates that are the lattice indices (i, j) divided by mt; the integer parts give
//     the square, the sum of the fractions which of its two triangles;
//  3. the layer: solving x = a u0 + b u1 + c u2 gives the prism radius s = a + b + c (the
//     radius of the flat triangle through x, which is |x| only at the vertices) and the
//     lateral weights (a, b, c) / s; the layer is floor((s - r_inner) / dr).
// The weights are then exact for the cell's own wedge map, so a linear field interpolates
// exactly.
//
// Boundaries: a point on a lateral edge or face between two cells goes to whichever the
// rounding of steps 1-2 picks (both are correct: the cells agree there, and the weights of
// the far vertex are zero up to rounding); a point on a radial level between layers goes to
// the outer layer (half-open layers), r_outer itself to the last layer. Points with
// s < r_inner or s > r_outer (relative slack 1e-12) and the centre are in no cell: the hole
// and the outside of the shell show through.
#pragma once

#include <array>

#include "mesh/point_locator.hpp"

namespace strata::mesh {

class ShellLocator {
 public:
  explicit ShellLocator(const ShellGrid& grid);

  bool locate(const Vec3d& p, Location& out) const;

  /// The lateral triangle whose cone contains direction `p` (steps 1 and 2 above); -1 for 0.
  std::int64_t lateral_triangle(const Vec3d& p) const { return lattice_triangle(p).id; }

 private:
  /// A lateral triangle by its lattice coordinates: square (i, j) of `diamond`, `odd` half.
  struct LatticeTriangle {
    std::int64_t id = -1;
    int diamond = 0, i = 0, j = 0;
    bool odd = false;
  };
  LatticeTriangle lattice_triangle(const Vec3d& p) const;
  /// Unit vector of lattice point (a, b) of diamond d, as ShellGrid::unit_vector computes it
  /// (without the id round trip).
  Vec3d lattice_unit_vector(int d, int a, int b) const;

  ShellGrid grid_;
  std::array<std::array<Vec3d, 4>, 10> corners_{};  ///< per diamond: top, left, bottom, right
  struct Face {
    Vec3d normal;               ///< unit, through the face's centre
    std::array<Vec3d, 3> dual;  ///< p . dual[k] = k-th barycentric of p (unnormalized)
    int diamond = 0;
    bool lower = false;  ///< the diamond's bottom face (i + j >= mt)
  };
  std::array<Face, 20> faces_{};
};

}  // namespace strata::mesh
