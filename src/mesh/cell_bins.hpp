// CellBins: a uniform bin grid over an unstructured mesh's cells, for point location.
//
// Every cell is listed in each bin its bounding box overlaps. The grid has about one bin per
// two cells (the box's aspect ratio kept), so a query reads one bin of a few tens of cells,
// tests their boxes and runs the exact parametric test on the survivors. The build is parallel and
// deterministic: count per bin (atomics), scan, fill, then sort each bin's list, so a point
// on a face shared by two cells goes to the lower cell id (unless a hint names the other).
#pragma once

#include <array>
#include <cstdint>
#include <variant>
#include <vector>

#include "mesh/point_locator.hpp"

namespace strata::mesh {

class CellBins {
 public:
  explicit CellBins(const UnstructuredMesh& mesh);

  /// As PointLocator::locate: out.cell, when it names a cell, is tried first.
  bool locate(const Vec3d& p, Location& out) const;

  const std::array<int, 3>& dims() const { return dims_; }
  /// Total entries over all bins (cells listed more than once count more than once).
  std::size_t entry_count() const { return cells_.size(); }

 private:
  using Sources = std::variant<UnstructuredCells<std::int32_t, float>, UnstructuredCells<std::int32_t, double>,
                               UnstructuredCells<std::int64_t, float>, UnstructuredCells<std::int64_t, double>>;
  std::array<int, 3> bin_of(const Vec3d& p) const;
  std::size_t flat(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims_[0]) * (j + static_cast<std::size_t>(dims_[1]) * k);
  }

  UnstructuredMesh mesh_;  ///< shares the arrays that sources_ views
  Sources sources_;
  Aabb bounds_;
  Vec3d inv_size_;  ///< bins per unit length along each axis
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> begin_;  ///< bin b's cells are cells_[begin_[b] .. begin_[b + 1])
  std::vector<std::uint32_t> cells_;
  std::vector<float> boxes_;  ///< 6 per cell: lo xyz, hi xyz, rounded outwards
};

}  // namespace strata::mesh
