// The NOISE kd-tree in span space, stored implicitly as a permutation of cell ids.
//
// The node over positions [b, e) of `order` is a leaf when e - b <= kKdLeafSize; otherwise
// its splitting cell sits at m = b + (e - b) / 2, cells of [b, m) have a key <= its key
// and cells of (m, e) a key >= it, the key being the min at even depths and the max at
// odd depths. Nothing but the permutation is stored: a node's bounds come from its
// ancestors' splitting cells, met on the way down.
#pragma once

#include <cstdint>
#include <vector>

#include "filters/span_cells.hpp"

namespace strata::filters {

/// Leaves scan their cells: larger leaves mean fewer levels to build and visit, more cells
/// tested near the query's boundary.
inline constexpr std::size_t kKdLeafSize = 16;

struct KdTree {
  std::vector<std::uint32_t> order;  ///< cell ids in tree order
  std::vector<FloatSpan> spans;      ///< the cache: range of order[i]; empty without it
};

/// Builds the tree over `entries` (reordered in place), in parallel.
KdTree build_kd_tree(std::vector<SpanEntry>& entries, bool cache);

/// Cells active for `value`: marks them in `bits` (if not null) and returns their number.
std::size_t search_kd_tree(const KdTree& tree, const SpanValues& values, double value, ActiveBits* bits,
                           QueryStats& stats);

}  // namespace strata::filters
