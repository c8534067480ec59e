// Cell subsets: the cells a mask selects, as a mesh of their own (threshold_cells and
// clip_cells return these), and the parallel compaction that builds them.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/parallel.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

/// The indices i in [0, n) with pred(i), in increasing order. Runs in parallel over fixed
/// chunks (count, scan, fill), so the result does not depend on the thread count.
template <class Pred>
std::vector<std::uint32_t> select_indices(std::size_t n, const Pred& pred) {
  constexpr std::size_t kChunk = 1 << 15;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::uint32_t> start(chunks);
  for_each(
      IndexRange{0, chunks},
      [&](std::size_t k) {
        std::uint32_t count = 0;
        for (std::size_t i = k * kChunk, end = std::min(n, i + kChunk); i < end; ++i) count += pred(i) ? 1 : 0;
        start[k] = count;
      },
      1);
  std::vector<std::uint32_t> out(exclusive_scan(start));
  for_each(
      IndexRange{0, chunks},
      [&](std::size_t k) {
        std::uint32_t o = start[k];
        for (std::size_t i = k * kChunk, end = std::min(n, i + kChunk); i < end; ++i)
          if (pred(i)) out[o++] = static_cast<std::uint32_t>(i);
      },
      1);
  return out;
}

/// The points a subset keeps, in increasing input order, and where each input point went.
struct PointSubset {
  std::vector<std::int64_t> ids;       ///< input id of each output point
  std::vector<std::int32_t> renumber;  ///< output id of each input point, -1 when dropped
};

/// The points with used[p] != 0.
PointSubset compact_points(std::span<const std::uint8_t> used);

/// The cells with keep[c] != 0 (every cell when keep is empty), in input order, as an
/// UnstructuredMesh (Float32 points, Int32 ids, the input's shapes) holding only the points
/// they use, renumbered in increasing input order, with every point and cell field copied.
mesh::Mesh extract_cells(const mesh::Mesh& input, std::span<const std::uint8_t> keep = {});

}  // namespace strata::filters
