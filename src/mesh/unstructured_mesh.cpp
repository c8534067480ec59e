#include "mesh/unstructured_mesh.hpp"

#include <atomic>
#include <cmath>

#include "core/parallel.hpp"

namespace strata::mesh {
namespace {

void check_points(const DataArray& points) {
  if (points.dtype() != DType::Float32 && points.dtype() != DType::Float64)
    fail("points must be Float32 or Float64, not {}", dtype_name(points.dtype()));
  if (points.components() != 3) fail("points must have 3 components, not {}", points.components());
}

void check_ids(const DataArray& ids, std::string_view what) {
  if (ids.dtype() != DType::Int32 && ids.dtype() != DType::Int64)
    fail("{} must be Int32 or Int64, not {}", what, dtype_name(ids.dtype()));
  if (ids.components() != 1) fail("{} must have one component, not {}", what, ids.components());
}

// Records the smallest failing index seen by any thread, so the error is deterministic.
struct FirstFailure {
  std::atomic<std::size_t> index{SIZE_MAX};
  void record(std::size_t i) {
    std::size_t current = index.load();
    while (i < current && !index.compare_exchange_weak(current, i)) {
    }
  }
  bool any() const { return index.load() != SIZE_MAX; }
};

}  // namespace

UnstructuredMesh::UnstructuredMesh(DataArray points, DataArray shapes, DataArray offsets, DataArray connectivity)
    : points_(std::move(points)),
      shapes_(std::move(shapes)),
      offsets_(std::move(offsets)),
      connectivity_(std::move(connectivity)),
      cell_count_(shapes_.size()) {
  check_points(points_);
  if (shapes_.dtype() != DType::UInt8 || shapes_.components() != 1) fail("cell shapes must be one UInt8 per cell");
  check_ids(offsets_, "offsets");
  check_ids(connectivity_, "connectivity");
  if (offsets_.dtype() != connectivity_.dtype()) fail("offsets and connectivity must have the same id type");
  if (offsets_.size() != cell_count_ + 1)
    fail("{} cells need {} offsets, got {}", cell_count_, cell_count_ + 1, offsets_.size());
}

UnstructuredMesh::UnstructuredMesh(DataArray points, CellShape shape, DataArray connectivity)
    : points_(std::move(points)), connectivity_(std::move(connectivity)), single_shape_(shape) {
  check_points(points_);
  check_ids(connectivity_, "connectivity");
  if (!is_valid_shape(static_cast<std::uint8_t>(shape))) fail("unknown cell shape {}", static_cast<int>(shape));
  const auto n = static_cast<std::size_t>(vertex_count(shape));
  if (connectivity_.size() % n != 0)
    fail("connectivity of {} ids is not a whole number of {}-vertex cells", connectivity_.size(), n);
  cell_count_ = connectivity_.size() / n;
}

void UnstructuredMesh::verify(std::string_view context) const {
  // Points: finite coordinates.
  FirstFailure bad_point;
  points_.visit([&](auto view) {
    for_each_chunk(IndexRange{0, view.size()}, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        for (int c = 0; c < 3; ++c)
          if (!std::isfinite(static_cast<double>(view(i, c)))) {
            bad_point.record(i);
            return;
          }
    });
  });
  if (bad_point.any()) fail("{}: point {} has a coordinate that is not finite", context, bad_point.index.load());

  // Cells: shape codes, offsets, ids.
  FirstFailure bad_cell;
  const auto npoints = static_cast<std::int64_t>(point_count());
  if (!single_shape_) {
    const auto conn_size = static_cast<std::int64_t>(connectivity_.size());
    offsets_.visit([&](auto offsets) {
      if constexpr (std::is_integral_v<typename decltype(offsets)::value_type>) {
        if (offsets(0) != 0) fail("{}: offsets must start at 0, not {}", context, static_cast<long long>(offsets(0)));
        if (static_cast<std::int64_t>(offsets(cell_count_)) != conn_size)
          fail("{}: offsets end at {} but connectivity has {} ids", context,
               static_cast<long long>(offsets(cell_count_)), conn_size);
      }
    });
  }
  visit_cells([&](const auto& cells) {
    for_each_chunk(IndexRange{0, cell_count_}, [&](std::size_t begin, std::size_t end) {
      CellIds ids;
      for (std::size_t i = begin; i < end; ++i) {
        bool bad = false;
        if (!single_shape_) {
          const auto code = static_cast<std::uint8_t>(cells.shape(i));
          const auto first = offsets_.as_int64(i), last = offsets_.as_int64(i + 1);
          bad = !is_valid_shape(code) || first < 0 || last < first || last > static_cast<std::int64_t>(connectivity_.size()) ||
                last - first != vertex_count(static_cast<CellShape>(code));
        }
        if (!bad) {
          cells.get(i, ids);
          for (int k = 0; k < ids.count; ++k) bad = bad || ids.ids[k] < 0 || ids.ids[k] >= npoints;
        }
        if (bad) {
          bad_cell.record(i);
          return;
        }
      }
    });
  });
  if (!bad_cell.any()) return;
  // Re-examine the first bad cell serially to report exactly what is wrong with it.
  const std::size_t i = bad_cell.index.load();
  if (!single_shape_) {
    const auto code = static_cast<int>(shapes_.as_int64(i));
    if (!is_valid_shape(static_cast<std::uint8_t>(code))) fail("{}: cell {} has unknown cell type {}", context, i, code);
    const auto first = offsets_.as_int64(i), last = offsets_.as_int64(i + 1);
    if (first < 0 || last < first || last > static_cast<std::int64_t>(connectivity_.size()))
      fail("{}: cell {} has inconsistent offsets {}..{}", context, i, first, last);
    const int expected = vertex_count(static_cast<CellShape>(code));
    if (last - first != expected)
      fail("{}: cell {} ({}) has {} vertices, expected {}", context, i,
           shape_info(static_cast<CellShape>(code)).name, last - first, expected);
  }
  CellIds ids;
  visit_cells([&](const auto& cells) { cells.get(i, ids); });
  for (int k = 0; k < ids.count; ++k)
    if (ids.ids[k] < 0 || ids.ids[k] >= npoints)
      fail("{}: cell {} refers to point {}, but there are {} points", context, i, ids.ids[k], npoints);
}

}  // namespace strata::mesh
