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

// Points (i, j, k) of a grid of `dims` at f(i, j, k), i fastest, as Real triples.
template <class Real, class F>
DataArray expand_points(const std::array<std::int64_t, 3>& dims, const F& f) {
  const auto n = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  std::vector<Real> xyz(3 * n);  // n >= 1: dims were checked
  for_each(IndexRange{0, n}, [&](std::size_t p) {
    const auto id = static_cast<std::int64_t>(p);
    const Vec3d v = f(id % dims[0], (id / dims[0]) % dims[1], id / (dims[0] * dims[1]));
    xyz[3 * p] = static_cast<Real>(v.x);
    xyz[3 * p + 1] = static_cast<Real>(v.y);
    xyz[3 * p + 2] = static_cast<Real>(v.z);
  });
  return DataArray::owned(std::move(xyz), 3);
}

}  // namespace

StructuredGrid image_grid(const Vec3d& origin, const Vec3d& spacing, const std::array<std::int64_t, 3>& dims,
                          const std::array<double, 9>& m) {
  const StructuredIndex checked(dims);  // before allocating
  auto at = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    const double u = static_cast<double>(i) * spacing.x, v = static_cast<double>(j) * spacing.y,
                 w = static_cast<double>(k) * spacing.z;
    return origin + Vec3d{m[0] * u + m[1] * v + m[2] * w, m[3] * u + m[4] * v + m[5] * w, m[6] * u + m[7] * v + m[8] * w};
  };
  return StructuredGrid(expand_points<double>(checked.dims(), at), dims);
}

StructuredGrid rectilinear_grid(const DataArray& x, const DataArray& y, const DataArray& z) {
  const std::array<std::int64_t, 3> dims{static_cast<std::int64_t>(x.size()), static_cast<std::int64_t>(y.size()),
                                         static_cast<std::int64_t>(z.size())};
  const StructuredIndex checked(dims);
  for (const DataArray* axis : {&x, &y, &z})
    if (axis->components() != 1) fail("rectilinear grid: an axis has {} components, not 1", axis->components());
  const std::vector<double> xs = x.to_vector<double>(), ys = y.to_vector<double>(), zs = z.to_vector<double>();
  auto at = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    return Vec3d{xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)], zs[static_cast<std::size_t>(k)]};
  };
  const bool single = x.dtype() == DType::Float32 && y.dtype() == DType::Float32 && z.dtype() == DType::Float32;
  return StructuredGrid(single ? expand_points<float>(dims, at) : expand_points<double>(dims, at), dims);
}

UnstructuredMesh explicit_cells(const StructuredGrid& grid) {
  const bool narrow = grid.point_count() <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) &&
                      grid.cell_count() * 8 <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  DataArray connectivity = narrow ? structured_connectivity<std::int32_t>(grid.index())
                                  : structured_connectivity<std::int64_t>(grid.index());
  return UnstructuredMesh(grid.points(), grid.cell_shape(), std::move(connectivity));
}

}  // namespace strata::mesh
