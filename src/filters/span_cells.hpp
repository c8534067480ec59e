// What the span-space trees share: a cell's range of values (computed exactly as the
// marching-tets engine computes it), its float copy rounded outwards, the field as the
// trees read it, and the bit set that collects a query's answer in ascending order.
#pragma once

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

#include "mesh/mesh.hpp"

namespace strata::filters {

/// Work done by queries; each query adds to it.
struct QueryStats {
  std::size_t nodes_visited = 0;  ///< tree nodes entered
  std::size_t cells_tested = 0;   ///< cells whose (min, max) was compared with the value
  /// Cells tested or taken untested with a whole subtree inside the query (the kd-tree's):
  /// cells_visited - cells_active is the work beyond the answer.
  std::size_t cells_visited = 0;
  std::size_t cells_active = 0;  ///< cells found active (k), summed over the values queried
};

/// The exact range of a cell's point values.
struct Span {
  double lo, hi;
};

/// The activity rule of iso_surface.cpp (`any_value_in`), in one place.
inline bool is_active(double lo, double hi, double value) { return lo <= value && value < hi; }

/// A range as floats rounded outwards: lo <= the exact min, hi >= the exact max, so a
/// cell active for v is a candidate (lo <= v < hi) in float terms too.
struct FloatSpan {
  float lo, hi;
};

inline float round_down(double x) {
  if (x >= FLT_MAX) return std::isinf(x) ? INFINITY : FLT_MAX;
  if (x < -FLT_MAX) return -INFINITY;
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -INFINITY);
  return f;
}

inline float round_up(double x) { return -round_down(-x); }

inline FloatSpan round_outwards(Span s) { return {round_down(s.lo), round_up(s.hi)}; }

/// One cell to index: its id and rounded range.
struct SpanEntry {
  std::uint32_t id;
  FloatSpan span;
};

/// The field as the trees read it at query time.
struct SpanValues {
  const mesh::Mesh* mesh = nullptr;
  DataArray values;  ///< Float32 or Float64 (other types are converted at build)
  int component = 0;
  /// Every indexed range is an exact float: candidates need no re-check.
  bool exact = true;
};

/// Ranges of the cells of one typed cell source, computed as iso_surface.cpp does (same
/// expressions, so NaNs fall the same way).
template <class Source, class T>
class CellSpans {
 public:
  CellSpans(const Source& source, ArrayView<T> values, int component)
      : source_(source), values_(values), component_(component) {}

  Span operator()(std::size_t cell) const {
    mesh::CellIds ids;
    source_.get(cell, ids);
    if (ids.shape == mesh::CellShape::Tetra) {
      const double s0 = value(ids.ids[0]), s1 = value(ids.ids[1]), s2 = value(ids.ids[2]), s3 = value(ids.ids[3]);
      return {std::min({s0, s1, s2, s3}), std::max({s0, s1, s2, s3})};
    }
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < ids.count; ++k) {
      const double s = value(ids.ids[k]);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    return {lo, hi};
  }

  /// The exact test, for candidates found through rounded ranges.
  bool active(std::uint32_t cell, double v) const {
    const Span s = (*this)(cell);
    return is_active(s.lo, s.hi, v);
  }

 private:
  double value(std::int64_t id) const { return static_cast<double>(values_(static_cast<std::size_t>(id), component_)); }

  const Source& source_;
  ArrayView<T> values_;
  int component_;
};

/// Calls f(spans) with the CellSpans of the mesh's cell source and the field's type.
template <class F>
decltype(auto) with_cell_spans(const SpanValues& v, F&& f) {
  return mesh::visit_cells(*v.mesh, [&](const auto& source) {
    using Source = std::decay_t<decltype(source)>;
    if (v.values.dtype() == DType::Float32)
      return f(CellSpans<Source, float>(source, v.values.view<float>(), v.component));
    return f(CellSpans<Source, double>(source, v.values.view<double>(), v.component));
  });
}

/// A query's answer: one bit per cell, so a union of several values has no duplicates and
/// comes out in ascending order in O(N / 64 + k).
class ActiveBits {
 public:
  explicit ActiveBits(std::size_t cells) : words_((cells + 63) / 64, 0) {}

  void set(std::uint32_t cell) { words_[cell >> 6] |= std::uint64_t{1} << (cell & 63); }

  std::size_t count() const {
    std::size_t n = 0;
    for (std::uint64_t w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }

  /// Appends the set cells in ascending order (growing `out` once).
  void append_to(std::vector<std::uint32_t>& out) const {
    out.reserve(out.size() + count());
    for (std::size_t i = 0; i < words_.size(); ++i)
      for (std::uint64_t w = words_[i]; w != 0; w &= w - 1)
        out.push_back(static_cast<std::uint32_t>(64 * i + static_cast<std::size_t>(std::countr_zero(w))));
  }

 private:
  std::vector<std::uint64_t> words_;
};

}  // namespace strata::filters
