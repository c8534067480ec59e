// Extents of VTK's structured datasets (ImageData, StructuredGrid, RectilinearGrid): six
// inclusive point indices "x0 x1 y0 y1 z0 z1", and the placement of a piece's values into
// the arrays of the whole grid.
//
// Pieces of one grid share their boundary points (VTK's piece extents overlap by one point
// layer) but not their cells. An axis of one point is flat: it has one layer of cells in
// the numbering (see mesh/structured_grid.hpp), so a 2D image still has cells.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace strata::io {

struct Extent {
  std::array<std::int64_t, 6> bounds{0, 0, 0, 0, 0, 0};

  std::int64_t lo(int axis) const { return bounds[static_cast<std::size_t>(2 * axis)]; }
  std::int64_t hi(int axis) const { return bounds[static_cast<std::size_t>(2 * axis + 1)]; }
  std::array<std::int64_t, 3> point_dims() const { return {hi(0) - lo(0) + 1, hi(1) - lo(1) + 1, hi(2) - lo(2) + 1}; }
  /// Cells per axis of this extent as a piece of `whole`: an axis flat in the whole grid has
  /// one layer, any other n - 1.
  std::array<std::int64_t, 3> cell_dims(const Extent& whole) const;
  bool contains(const Extent& inner) const;
  bool operator==(const Extent&) const = default;
};

inline std::uint64_t product(const std::array<std::int64_t, 3>& d) {
  return static_cast<std::uint64_t>(d[0]) * static_cast<std::uint64_t>(d[1]) * static_cast<std::uint64_t>(d[2]);
}

/// Six integers with lo <= hi on each axis and fewer than 2^30 points per axis; nullopt
/// otherwise.
std::optional<Extent> parse_extent(std::string_view text);

/// Copies a block of tuples laid out over `part_dims` (i fastest) into `whole`, laid out over
/// `whole_dims`, starting at index `offset`; `tuple_bytes` bytes per tuple.
void place_block(std::span<std::byte> whole, const std::array<std::int64_t, 3>& whole_dims,
                 std::span<const std::byte> part, const std::array<std::int64_t, 3>& part_dims,
                 const std::array<std::int64_t, 3>& offset, std::size_t tuple_bytes);

}  // namespace strata::io
