// One cell as algorithms see it, whatever mesh it came from.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/math.hpp"
#include "mesh/cell_shape.hpp"

namespace strata::mesh {

/// A cell's shape and its vertices' point ids.
struct CellIds {
  CellShape shape = CellShape::Vertex;
  int count = 0;
  std::array<std::int64_t, kMaxCellVertices> ids{};
};

/// A cell with its vertex coordinates loaded.
struct Cell : CellIds {
  std::array<Vec3d, kMaxCellVertices> points{};
  std::span<const Vec3d> coordinates() const { return {points.data(), static_cast<std::size_t>(count)}; }
};

}  // namespace strata::mesh
