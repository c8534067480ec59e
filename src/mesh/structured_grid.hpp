// StructuredGrid: a curvilinear grid — point dimensions plus one explicit point per grid
// node — whose cells are implicit, as VTK's vtkStructuredGrid (and a rectilinear grid once
// its axes are expanded) has them.
//
// Point (i, j, k) has id i + nx * (j + ny * k). An axis may have a single point (a flat
// grid, as every 2D image is): the cells are then quads (two axes of more than one point),
// lines (one) or one vertex (none). Cell (i, j, k) has id i + cx * (j + cy * k) with
// c = max(n - 1, 1) per axis, as vtkStructuredData numbers them. Hexahedra have VTK's
// hexahedron ordering; a quad goes (0,0), (1,0), (1,1), (0,1) over its two axes in x, y, z
// order, which is VTK's pixel order (0, 1, 3, 2) made a quad's.
#pragma once

#include <array>
#include <cstdint>

#include "core/data_array.hpp"
#include "mesh/cell.hpp"
#include "mesh/unstructured_mesh.hpp"

namespace strata::mesh {

/// The index arithmetic of a structured grid of `dims` points, shared by every typed source.
class StructuredIndex {
 public:
  StructuredIndex() = default;
  explicit StructuredIndex(const std::array<std::int64_t, 3>& dims);

  const std::array<std::int64_t, 3>& dims() const { return dims_; }
  std::size_t point_count() const { return static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]); }
  std::size_t cell_count() const { return cell_count_; }
  CellShape shape() const { return shape_; }

  void get(std::size_t cell, CellIds& out) const {
    const auto c = static_cast<std::int64_t>(cell);
    const std::int64_t i = c % cells_[0], j = (c / cells_[0]) % cells_[1], k = c / (cells_[0] * cells_[1]);
    const std::int64_t base = i + dims_[0] * (j + dims_[1] * k);  // flat axes have i, j or k 0
    const std::int64_t a = step_[0], b = step_[1], z = step_[2];
    out.shape = shape_;
    switch (shape_) {
      case CellShape::Hexahedron:
        out.count = 8;
        out.ids = {base, base + a, base + a + b, base + b, base + z, base + a + z, base + a + b + z, base + b + z};
        return;
      case CellShape::Quad:
        out.count = 4;
        out.ids = {base, base + a, base + a + b, base + b};
        return;
      case CellShape::Line:
        out.count = 2;
        out.ids = {base, base + a};
        return;
      default:
        out.count = 1;
        out.ids = {base};
        return;
    }
  }

 private:
  std::array<std::int64_t, 3> dims_{1, 1, 1};
  std::array<std::int64_t, 3> cells_{1, 1, 1};  // cells per axis, at least 1
  std::array<std::int64_t, 3> step_{0, 0, 0};   // point-id steps of the non-flat axes, in axis order
  std::size_t cell_count_ = 1;
  CellShape shape_ = CellShape::Vertex;
};

class StructuredGrid {
 public:
  StructuredGrid() = default;
  /// `points` are Float32 or Float64 triples, dims[0] * dims[1] * dims[2] of them, i fastest;
  /// each dimension is at least 1.
  StructuredGrid(DataArray points, const std::array<std::int64_t, 3>& dims);

  const DataArray& points() const { return points_; }
  const std::array<std::int64_t, 3>& dims() const { return index_.dims(); }
  std::size_t point_count() const { return index_.point_count(); }
  std::size_t cell_count() const { return index_.cell_count(); }
  /// The shape of every cell (hexahedron, quad, line or vertex, by the axes that are flat).
  CellShape cell_shape() const { return index_.shape(); }
  const StructuredIndex& index() const { return index_; }

  template <class F>
  decltype(auto) visit_cells(F&& f) const;

 private:
  DataArray points_;
  StructuredIndex index_;
};

/// Typed access to a StructuredGrid's cells (Real: the coordinate type).
template <class Real>
class StructuredCells {
 public:
  explicit StructuredCells(const StructuredGrid& grid) : points_(grid.points().view<Real>()), index_(grid.index()) {}

  std::size_t cell_count() const { return index_.cell_count(); }
  std::size_t point_count() const { return index_.point_count(); }
  CellShape shape(std::size_t) const { return index_.shape(); }
  void get(std::size_t cell, CellIds& out) const { index_.get(cell, out); }
  Vec3d point(std::int64_t id) const {
    const auto i = static_cast<std::size_t>(id);
    return {static_cast<double>(points_(i, 0)), static_cast<double>(points_(i, 1)),
            static_cast<double>(points_(i, 2))};
  }

 private:
  ArrayView<Real> points_;
  StructuredIndex index_;
};

template <class F>
decltype(auto) StructuredGrid::visit_cells(F&& f) const {
  if (points_.dtype() == DType::Float64) return f(StructuredCells<double>(*this));
  return f(StructuredCells<float>(*this));
}

/// An image's grid with its points made explicit: point (i, j, k) at
/// origin + direction * ((i, j, k) * spacing), direction row-major. For the images a
/// UniformGrid cannot hold: flat, mirrored (spacing <= 0) or rotated ones. Float64 points.
StructuredGrid image_grid(const Vec3d& origin, const Vec3d& spacing, const std::array<std::int64_t, 3>& dims,
                          const std::array<double, 9>& direction = {1, 0, 0, 0, 1, 0, 0, 0, 1});

/// A rectilinear grid's points (x[i], y[j], z[k]): Float32 when all three axes are Float32
/// arrays, Float64 otherwise. Each axis is a one-component array of its point count.
StructuredGrid rectilinear_grid(const DataArray& x, const DataArray& y, const DataArray& z);

/// The same cells made explicit (one shape, Int32 ids where they fit), over the grid's own
/// points array: for the code that needs connectivity (point location, joining blocks).
UnstructuredMesh explicit_cells(const StructuredGrid& grid);

}  // namespace strata::mesh
