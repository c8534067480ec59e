// PointLocator: the cell that contains a point, and the interpolation weights of its
// vertices there — what the texture-mapped slice asks for every pixel, and what probes and
// ray-cast volume rendering need.
//
// The mesh kind picks the method (the TERRA paper's "hierarchical grid search", made O(1)
// where the grid allows it):
//   uniform grid  index arithmetic: cell (i, j, k) = floor((p - origin) / spacing), and the
//                 trilinear weights from the fractions;
//   shell grid    index arithmetic too (see shell_locator.hpp): radial layer, icosahedral
//                 face, lattice square and triangle, with the prism's exact weights;
//   unstructured  a bin grid over the cells' bounding boxes (cell_bins.hpp), built in
//                 parallel, then the exact parametric test of each candidate
//                 (parametric_inverse.hpp) until one contains the point.
//
// Points on a face shared by two cells go to one of them (which one is stated per kind);
// the weights are then the same up to rounding, because the cells agree on the face. A point
// outside the mesh gives no cell. The locator keeps a copy of the mesh's geometry (its arrays
// are shared, not copied), so it stays valid when the Mesh it was built from goes away.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>

#include "mesh/mesh.hpp"

namespace strata::mesh {

/// Where a point lies: its cell and the weights of that cell's vertices (VTK's ordering).
struct Location {
  std::int64_t cell = -1;  ///< -1: in no cell
  int count = 0;           ///< vertices of the cell
  std::array<std::int64_t, kMaxCellVertices> ids{};
  std::array<double, kMaxCellVertices> weights{};

  /// The weighted sum of a point field's values (one per mesh point).
  template <class T>
  double interpolate(const T* values) const {
    double v = 0;
    for (int k = 0; k < count; ++k) v += weights[k] * static_cast<double>(values[ids[k]]);
    return v;
  }
};

class CellBins;
class ShellLocator;

class PointLocator {
 public:
  /// Builds the locator for a mesh of 3D cells (uniform and shell grids build nothing).
  /// Throws strata::Error for a mesh without 3D cells.
  explicit PointLocator(const Mesh& mesh);
  ~PointLocator();
  PointLocator(PointLocator&&) noexcept;
  PointLocator& operator=(PointLocator&&) noexcept;

  /// Fills `out` and returns true when `p` lies in a cell; otherwise out.cell = -1. On an
  /// unstructured mesh a cell already in out.cell (the previous answer) is tried first, so
  /// coherent queries — neighbouring pixels — skip the bin search; pass a fresh Location
  /// (cell -1) for none. The hint may decide which of two cells gets a point on their
  /// shared face, never whether a point is found.
  bool locate(const Vec3d& p, Location& out) const;

  /// Bounds of the mesh's points.
  const Aabb& bounds() const { return bounds_; }

 private:
  Geometry geometry_;
  Aabb bounds_;
  std::unique_ptr<ShellLocator> shell_;
  std::unique_ptr<CellBins> bins_;
};

/// The trilinear location of `p` in a uniform grid (exposed for tests and fast paths).
bool locate_in_uniform(const UniformGrid& grid, const Vec3d& p, Location& out);

}  // namespace strata::mesh
