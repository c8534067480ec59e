// A centred interval tree (Edelsbrunner) over the cells' ranges [min, max), in flat arrays.
//
// An inner node has a centre c (the median of its cells' minima) and keeps the cells whose
// range contains it (min <= c < max) twice: sorted by min ascending in `by_lo` and by max
// descending in `by_hi`, at the same positions [begin, end). Cells entirely below c go to
// the left child, entirely above to the right, so each side holds at most half. A value
// v < c takes a prefix of the node's by_lo list (their max exceeds c, hence v) and goes
// left; v >= c takes a prefix of by_hi and goes right: one path, O(log N + k).
// A leaf keeps its cells in by_lo order in both arrays and tests each one.
#pragma once

#include <cstdint>
#include <vector>

#include "filters/span_cells.hpp"

namespace strata::filters {

inline constexpr std::size_t kIntervalLeafSize = 16;

struct IntervalNode {
  float center = 0;
  std::uint32_t begin = 0, end = 0;  ///< the node's cells in by_lo / by_hi
  std::int32_t left = -1, right = -1;
  bool leaf = false;
};

struct IntervalTree {
  std::vector<IntervalNode> nodes;          ///< nodes[0] is the root (none for no cells)
  std::vector<std::uint32_t> by_lo, by_hi;  ///< cell ids
  std::vector<float> lo, hi;                ///< the cache: min of by_lo[i], max of by_hi[i]
};

/// Builds the tree over `entries` (reordered in place), in parallel.
IntervalTree build_interval_tree(std::vector<SpanEntry>& entries, bool cache);

/// Cells active for `value`: marks them in `bits` (if not null) and returns their number.
std::size_t search_interval_tree(const IntervalTree& tree, const SpanValues& values, double value, ActiveBits* bits,
                                 QueryStats& stats);

}  // namespace strata::filters
