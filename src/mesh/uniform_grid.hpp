// UniformGrid: origin, spacing and point dimensions; its hexahedral cells are implicit.
//
// Point (i, j, k) has id i + nx * (j + ny * k) and sits at origin + (i, j, k) * spacing;
// cell (i, j, k) has id i + (nx - 1) * (j + (ny - 1) * k) and VTK's hexahedron ordering.
#pragma once

#include <array>

#include "mesh/cell.hpp"

namespace strata::mesh {

class UniformGrid {
 public:
  UniformGrid() = default;
  /// `dims` are point counts per axis (each >= 2), `spacing` must be positive.
  UniformGrid(const Vec3d& origin, const Vec3d& spacing, const std::array<std::int64_t, 3>& dims);

  const Vec3d& origin() const { return origin_; }
  const Vec3d& spacing() const { return spacing_; }
  const std::array<std::int64_t, 3>& dims() const { return dims_; }
  std::size_t point_count() const { return static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]); }
  std::size_t cell_count() const {
    return static_cast<std::size_t>((dims_[0] - 1) * (dims_[1] - 1) * (dims_[2] - 1));
  }

  CellShape shape(std::size_t) const { return CellShape::Hexahedron; }

  void get(std::size_t cell, CellIds& out) const {
    const std::int64_t cx = dims_[0] - 1, cy = dims_[1] - 1;
    const auto c = static_cast<std::int64_t>(cell);
    const std::int64_t i = c % cx, j = (c / cx) % cy, k = c / (cx * cy);
    const std::int64_t sx = 1, sy = dims_[0], sz = dims_[0] * dims_[1];
    const std::int64_t base = i + sy * j + sz * k;
    out.shape = CellShape::Hexahedron;
    out.count = 8;
    out.ids = {base, base + sx, base + sx + sy, base + sy, base + sz, base + sx + sz, base + sx + sy + sz,
               base + sy + sz};
  }

  Vec3d point(std::int64_t id) const {
    const std::int64_t i = id % dims_[0], j = (id / dims_[0]) % dims_[1], k = id / (dims_[0] * dims_[1]);
    return {origin_.x + static_cast<double>(i) * spacing_.x, origin_.y + static_cast<double>(j) * spacing_.y,
            origin_.z + static_cast<double>(k) * spacing_.z};
  }

  template <class F>
  decltype(auto) visit_cells(F&& f) const {
    return f(*this);
  }

 private:
  Vec3d origin_{0, 0, 0};
  Vec3d spacing_{1, 1, 1};
  std::array<std::int64_t, 3> dims_{2, 2, 2};
};

}  // namespace strata::mesh
