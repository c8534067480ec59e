// SpanIndex: which cells does the isosurface of value v cross? Answered without a scan.
//
// Each cell is a point (min, max) in span space: the range of a point field over its
// vertices. A cell is active for v when min <= v < max, the rule the marching-tets engine
// applies (iso_surface.cpp), so an index and a full scan visit exactly the same cells.
// Cells that can never be active (min == max, or a NaN value) are left out of the index.
//
// Two kinds, both built in parallel once per field and reused for every isovalue:
//  - KdTree (NOISE, Livnat et al. 1996): a 2D kd-tree over the points (min, max), split
//    at the median alternately on min and on max, stored implicitly as a permutation of
//    cell ids (4 bytes per cell). A query costs O(sqrt(N) + k) for N cells, k active. An
//    optional cache of (min, max) per cell (8 bytes more) saves re-reading the cells'
//    vertices and values at every node visited.
//  - IntervalTree (Edelsbrunner 1980): a centred interval tree whose nodes keep their
//    cells twice, sorted by min and by max (8 bytes per cell, +8 with the cache, plus
//    about 24 bytes per node). A query costs O(log N + k).
// Ranges are kept as floats rounded outwards; for a field whose values are not all exact
// floats (Float64, large integers), every candidate is re-checked with the exact values,
// so answers are exact for any field type.
//
// The index refers to the mesh it was built from (the uncached trees read cells and
// values at query time): that mesh and its field arrays must outlive the index and keep
// their values. Rebuild the index when the field changes (each timestep).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/name_table.hpp"
#include "filters/span_cells.hpp"
#include "filters/span_interval_tree.hpp"
#include "filters/span_kd_tree.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

enum class SpanIndexKind { KdTree, IntervalTree };
inline constexpr NameTable<SpanIndexKind, 2> kSpanIndexKindNames{
    {{{SpanIndexKind::KdTree, "kd"}, {SpanIndexKind::IntervalTree, "interval"}}}};

/// "kd" or "interval".
std::string_view span_index_kind_name(SpanIndexKind kind);
/// Inverse of span_index_kind_name; nullopt for another name.
std::optional<SpanIndexKind> span_index_kind_from_name(std::string_view name);

class SpanIndex {
 public:
  /// Indexes the cells of `mesh` by the range of point field `field` (component
  /// `component`). Throws strata::Error for a missing or non-point field, a bad component,
  /// or more than 2^32 - 1 cells.
  static SpanIndex build(const mesh::Mesh& mesh, const std::string& field, SpanIndexKind kind,
                         bool cache_min_max = true, int component = 0);

  /// Number of cells active for `value` (min <= value < max).
  std::size_t count(double value, QueryStats* stats = nullptr) const;
  /// Cells active for any of `values`, each counted once.
  std::size_t count(std::span<const double> values, QueryStats* stats = nullptr) const;
  /// Appends the ids of the cells active for `value`, ascending. The count is known before
  /// anything is written, so `out` grows exactly once.
  void query(double value, std::vector<std::uint32_t>& out, QueryStats* stats = nullptr) const;
  /// Appends the ids of the cells active for any of `values`, ascending, without duplicates.
  void query(std::span<const double> values, std::vector<std::uint32_t>& out, QueryStats* stats = nullptr) const;

  SpanIndexKind kind() const { return kind_; }
  const std::string& field() const { return field_; }
  int component() const { return component_; }
  bool caches_min_max() const { return cache_; }
  /// Cells of the mesh it was built for, and how many of them it holds (those that can be active).
  std::size_t cell_count() const { return cell_count_; }
  std::size_t indexed_cell_count() const { return indexed_; }
  std::size_t point_count() const { return point_count_; }
  /// Bytes the index holds (ids, cached ranges, tree nodes, a converted field if any).
  std::size_t memory_bytes() const;
  /// Throws strata::Error unless the index was built for `field` (and `component`) of
  /// `mesh`: same cell and point counts and the same field array.
  void check_matches(const mesh::Mesh& mesh, std::string_view field, int component) const;

 private:
  SpanIndex() = default;
  // Marks the cells active for `value` in `bits` (when not null); returns how many.
  std::size_t search(double value, ActiveBits* bits, QueryStats* stats) const;

  SpanIndexKind kind_ = SpanIndexKind::KdTree;
  std::string field_;
  int component_ = 0;
  bool cache_ = true;
  std::size_t cell_count_ = 0, point_count_ = 0, indexed_ = 0;
  const mesh::Mesh* mesh_ = nullptr;
  const void* field_address_ = nullptr;  // the field array it was built from
  SpanValues values_;                    // the field as the trees read it
  std::size_t converted_bytes_ = 0;      // values_ when it is a converted copy
  KdTree kd_;
  IntervalTree interval_;
};

}  // namespace strata::filters
