#include "mesh/structured_grid.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace strata::mesh {

StructuredIndex::StructuredIndex(const std::array<std::int64_t, 3>& dims) : dims_(dims) {
  for (int a = 0; a < 3; ++a)
    if (dims[a] < 1 || dims[a] > (std::int64_t{1} << 30))
      fail("structured grid: dimension {} has {} points (need 1 to 2^30)", a, dims[a]);
  if (dims[0] * dims[1] > (std::int64_t{1} << 40) / dims[2])
    fail("structured grid: {}x{}x{} points is too large", dims[0], dims[1], dims[2]);
  const std::array<std::int64_t, 3> stride{1, dims[0], dims[0] * dims[1]};
  int axes = 0;
  cell_count_ = 1;
  for (int a = 0; a < 3; ++a) {
    cells_[a] = std::max<std::int64_t>(dims[a] - 1, 1);
    cell_count_ *= static_cast<std::size_t>(cells_[a]);
    if (dims[a] > 1) step_[axes++] = stride[a];
  }
  constexpr CellShape kByAxes[] = {CellShape::Vertex, CellShape::Line, CellShape::Quad, CellShape::Hexahedron};
  shape_ = kByAxes[axes];
}

StructuredGrid::StructuredGrid(DataArray points, const std::array<std::int64_t, 3>& dims)
    : points_(std::move(points)), index_(dims) {
  if (points_.dtype() != DType::Float32 && points_.dtype() != DType::Float64)
    fail("structured grid: points must be Float32 or Float64, not {}", dtype_name(points_.dtype()));
  if (points_.components() != 3) fail("structured grid: points have {} components, not 3", points_.components());
  if (points_.size() != index_.point_count())
    fail("structured grid: {} points for {}x{}x{} dimensions ({} expected)", points_.size(), dims[0], dims[1],
         dims[2], index_.point_count());
}

namespace {

template <class Id>
DataArray structured_connectivity(const StructuredIndex& index) {
  const int per_cell = vertex_count(index.shape());
  std::vector<Id> ids(index.cell_count() * static_cast<std::size_t>(per_cell));
  for_each(IndexRange{0, index.cell_count()}, [&](std::size_t c) {
    CellIds cell;
    index.get(c, cell);
    for (int k = 0; k < per_cell; ++k) ids[c * static_cast<std::size_t>(per_cell) + k] = static_cast<Id>(cell.ids[k]);
  });
  return DataArray::owned(std::move(ids));
}

}  // namespace

UnstructuredMesh explicit_cells(const StructuredGrid& grid) {
  const bool narrow = grid.point_count() <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) &&
                      grid.cell_count() * 8 <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  DataArray connectivity = narrow ? structured_connectivity<std::int32_t>(grid.index())
                                  : structured_connectivity<std::int64_t>(grid.index());
  return UnstructuredMesh(grid.points(), grid.cell_shape(), std::move(connectivity));
}

}  // namespace strata::mesh
