// The shape functions of VTK's nonlinear cells: where each node sits in the cell's
// parametric space, and the weight of each node at any parametric point.
//
// Subdivision above level 1 places points inside a cell (mesh/nonlinear_cells.hpp), and a
// point's position and every point field there are the nodes' values weighted by these
// functions, as VTK interpolates the cell (vtkCell::InterpolateFunctions).
//   Quadratic cells: the unique function of the cell's polynomial space that is 1 at one
//     node and 0 at the others (the space's Vandermonde matrix on the nodes, inverted once
//     per type). The spaces, which reproduce VTK 9.1's InterpolateFunctions to 1e-15:
//       edge {1, r, r^2}; triangle P2; biquadratic triangle P2 + the bubble rs(1 - r - s);
//       quad serendipity {P2, r^2 s, r s^2}; biquadratic quad Q2; quadratic-linear quad
//       {1, r, r^2} x {1, s}; tetra P2; hexahedron serendipity (P2, r^2 s, r^2 t, s^2 r,
//       s^2 t, t^2 r, t^2 s, r s t, r^2 s t, r s^2 t, r s t^2); triquadratic hexahedron Q2;
//       biquadratic-quadratic hexahedron serendipity(r, s) x {1, t, t^2}; wedge {P2(r, s) x
//       {1, t}, t^2, r t^2, s t^2}; quadratic-linear wedge P2(r, s) x {1, t};
//       biquadratic-quadratic wedge P2(r, s) x {1, t, t^2}.
//     The quadratic pyramid (27) has none here: its level-1 split is used at every level.
//   Lagrange cells: products of 1D Lagrange polynomials on the lattice
//     (mesh/lagrange_cells.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/math.hpp"
#include "mesh/lagrange_cells.hpp"

namespace strata::mesh {

class CellInterpolation {
 public:
  /// The interpolation of VTK type `vtk_type` (quadratic types 21-34 but 27, and Lagrange
  /// types 68-73 of `degrees`, which other types ignore), or null for a type without one.
  /// Built once per type and degrees, and kept (thread-safe).
  static const CellInterpolation* of(std::uint8_t vtk_type, const LagrangeDegrees& degrees = {});

  /// Each node's parametric coordinates, in VTK's node order.
  std::span<const Vec3d> nodes() const { return nodes_; }
  /// The weight of each node at parametric point `r` (out.size() == nodes().size()); the
  /// weights sum to 1.
  void weights(const Vec3d& r, std::span<double> out) const;

  // (public for the cache; use of())
  struct Term {
    double coefficient;
    std::array<std::uint8_t, 3> powers;
  };
  using Polynomial = std::vector<Term>;
  CellInterpolation(std::uint8_t vtk_type, const LagrangeDegrees& degrees, std::vector<Vec3d> nodes,
                    std::vector<Polynomial> basis);

 private:
  std::uint8_t vtk_type_;
  LagrangeDegrees degrees_;
  std::vector<Vec3d> nodes_;
  std::vector<LatticePoint> lattice_;  // Lagrange cells
  std::vector<Polynomial> basis_;      // quadratic cells: the space's basis...
  std::vector<double> inverse_;        // ... and the inverse of its Vandermonde matrix (row-major, transposed)
};

}  // namespace strata::mesh
