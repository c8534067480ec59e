// UnstructuredMesh: explicit points and cells of mixed shapes, all held as array views.
//
// Cells use the compressed layout VTK and most solvers share: a shape code per cell
// (VTK's type ids, see cell_shape.hpp), `offsets` with cell_count + 1 entries and the
// vertex ids of cell i in connectivity[offsets[i] .. offsets[i+1]). A mesh of one shape
// needs neither shapes nor offsets (the single-shape fast path): cell i is
// connectivity[i * n .. (i + 1) * n). Points are Float32 or Float64 triples; ids are Int32
// or Int64 (offsets and connectivity alike). Any of them may be a solver's own memory.
#pragma once

#include <optional>

#include "core/data_array.hpp"
#include "mesh/cell.hpp"

namespace strata::mesh {

class UnstructuredMesh {
 public:
  UnstructuredMesh() = default;
  /// Mixed shapes. Checks types and sizes (cheap); call verify() for a full check of the ids.
  UnstructuredMesh(DataArray points, DataArray shapes, DataArray offsets, DataArray connectivity);
  /// One shape for every cell.
  UnstructuredMesh(DataArray points, CellShape shape, DataArray connectivity);

  std::size_t point_count() const { return points_.size(); }
  std::size_t cell_count() const { return cell_count_; }
  const DataArray& points() const { return points_; }
  const DataArray& shapes() const { return shapes_; }
  const DataArray& offsets() const { return offsets_; }
  const DataArray& connectivity() const { return connectivity_; }
  /// The shape of every cell, when the mesh has only one.
  std::optional<CellShape> single_shape() const { return single_shape_; }

  /// Full O(N) consistency check: shape codes, offsets monotonic and matching each shape's
  /// vertex count, ids in [0, point_count), finite coordinates. Throws strata::Error naming
  /// the first bad cell or point, prefixed with `context` (a file name, say).
  void verify(std::string_view context = "mesh") const;

  /// Calls f(source) with a typed cell source (see UnstructuredCells below).
  template <class F>
  decltype(auto) visit_cells(F&& f) const;

 private:
  DataArray points_, shapes_, offsets_, connectivity_;
  std::optional<CellShape> single_shape_;
  std::size_t cell_count_ = 0;
};

/// Typed access to an UnstructuredMesh's cells: Id is the id type, Real the coordinate type.
template <class Id, class Real>
class UnstructuredCells {
 public:
  UnstructuredCells(const UnstructuredMesh& mesh)
      : points_(mesh.points().view<Real>()),
        connectivity_(mesh.connectivity().view<Id>()),
        cell_count_(mesh.cell_count()),
        single_(mesh.single_shape()) {
    if (single_) {
      single_count_ = vertex_count(*single_);
    } else {
      shapes_ = mesh.shapes().view<std::uint8_t>();
      offsets_ = mesh.offsets().view<Id>();
    }
  }

  std::size_t cell_count() const { return cell_count_; }
  std::size_t point_count() const { return points_.size(); }

  CellShape shape(std::size_t cell) const {
    return single_ ? *single_ : static_cast<CellShape>(shapes_(cell));
  }

  void get(std::size_t cell, CellIds& out) const {
    std::size_t begin;
    if (single_) {
      out.shape = *single_;
      out.count = single_count_;
      begin = cell * static_cast<std::size_t>(single_count_);
    } else {
      out.shape = static_cast<CellShape>(shapes_(cell));
      begin = static_cast<std::size_t>(offsets_(cell));
      out.count = static_cast<int>(offsets_(cell + 1) - offsets_(cell));
    }
    for (int k = 0; k < out.count; ++k) out.ids[k] = static_cast<std::int64_t>(connectivity_(begin + k));
  }

  /// When every cell has the same shape and the connectivity is packed, the ids of cell i
  /// start at packed_ids() + i * vertex_count(shape); null otherwise. Filters that scan all
  /// cells use it for a tight first pass.
  const Id* packed_ids() const { return single_ && connectivity_.contiguous() ? connectivity_.data() : nullptr; }

  Vec3d point(std::int64_t id) const {
    const auto i = static_cast<std::size_t>(id);
    return {static_cast<double>(points_(i, 0)), static_cast<double>(points_(i, 1)),
            static_cast<double>(points_(i, 2))};
  }

 private:
  ArrayView<Real> points_;
  ArrayView<Id> connectivity_;
  ArrayView<Id> offsets_;
  ArrayView<std::uint8_t> shapes_;
  std::size_t cell_count_;
  std::optional<CellShape> single_;
  int single_count_ = 0;
};

template <class F>
decltype(auto) UnstructuredMesh::visit_cells(F&& f) const {
  const bool wide_ids = connectivity_.dtype() == DType::Int64;
  const bool double_points = points_.dtype() == DType::Float64;
  if (wide_ids) {
    if (double_points) return f(UnstructuredCells<std::int64_t, double>(*this));
    return f(UnstructuredCells<std::int64_t, float>(*this));
  }
  if (double_points) return f(UnstructuredCells<std::int32_t, double>(*this));
  return f(UnstructuredCells<std::int32_t, float>(*this));
}

}  // namespace strata::mesh
