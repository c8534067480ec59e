#include "filters/span_interval_tree.hpp"

#include <algorithm>

#include "core/parallel.hpp"

namespace strata::filters {
namespace {

// Subtrees at least this large are built as separate tasks.
constexpr std::size_t kParallelBuild = std::size_t{1} << 15;

constexpr auto lo_less = [](const SpanEntry& a, const SpanEntry& b) { return a.span.lo < b.span.lo; };
constexpr auto hi_greater = [](const SpanEntry& a, const SpanEntry& b) { return a.span.hi > b.span.hi; };

// Builds subtrees in pre-order. Entries are partitioned in place, so a node's cells sit at
// their final positions: [left subtree | node's own cells | right subtree].
class IntervalBuilder {
 public:
  IntervalBuilder(std::vector<SpanEntry>& entries, IntervalTree& tree, bool cache)
      : entries_(entries.data()), tree_(tree), cache_(cache) {}

  // The subtree over [b, e), children built as parallel tasks while they are large.
  std::vector<IntervalNode> build(std::size_t b, std::size_t e) {
    std::vector<IntervalNode> out;
    if (e - b < kParallelBuild) {
      build_into(b, e, out);
      return out;
    }
    const IntervalNode node = make_node(b, e);
    std::vector<IntervalNode> left, right;
    parallel_invoke([&] { left = build(b, node.begin); }, [&] { right = build(node.end, e); });
    out.push_back(node);
    out[0].left = append(left, out);
    out[0].right = append(right, out);
    return out;
  }

 private:
  // Serial pre-order build appending to `out`; returns the subtree's root, -1 if empty.
  std::int32_t build_into(std::size_t b, std::size_t e, std::vector<IntervalNode>& out) {
    if (b == e) return -1;
    const auto index = static_cast<std::int32_t>(out.size());
    out.push_back(make_node(b, e));
    const IntervalNode node = out.back();
    if (node.leaf) return index;
    const std::int32_t left = build_into(b, node.begin, out);
    const std::int32_t right = build_into(node.end, e, out);
    out[index].left = left;
    out[index].right = right;
    return index;
  }

  // Appends subtree `part` to `out`, shifting its child indices; returns its root.
  static std::int32_t append(const std::vector<IntervalNode>& part, std::vector<IntervalNode>& out) {
    if (part.empty()) return -1;
    const auto offset = static_cast<std::int32_t>(out.size());
    for (IntervalNode node : part) {
      if (node.left >= 0) node.left += offset;
      if (node.right >= 0) node.right += offset;
      out.push_back(node);
    }
    return offset;
  }

  // Splits [b, e) around the median minimum (or makes a leaf) and stores the node's cells.
  IntervalNode make_node(std::size_t b, std::size_t e) {
    SpanEntry* first = entries_ + b;
    SpanEntry* last = entries_ + e;
    IntervalNode node;
    if (e - b <= kIntervalLeafSize) {
      std::sort(first, last, lo_less);
      store(b, e, true);
      node.begin = static_cast<std::uint32_t>(b);
      node.end = static_cast<std::uint32_t>(e);
      node.leaf = true;
      return node;
    }
    SpanEntry* median = first + (e - b) / 2;
    std::nth_element(first, median, last, lo_less);
    const float c = median->span.lo;
    // Below c | containing c | above c. The median cell contains c (its min < its max).
    SpanEntry* mid = std::partition(first, last, [c](const SpanEntry& s) { return s.span.hi <= c; });
    SpanEntry* above = std::partition(mid, last, [c](const SpanEntry& s) { return s.span.lo <= c; });
    node.center = c;
    node.begin = static_cast<std::uint32_t>(mid - entries_);
    node.end = static_cast<std::uint32_t>(above - entries_);
    std::sort(mid, above, lo_less);
    store(node.begin, node.end, false);
    return node;
  }

  // Writes the cells at [b, e), sorted by min, to by_lo (and, for a leaf, by_hi), then for
  // an inner node sorts them by max descending into by_hi.
  void store(std::size_t b, std::size_t e, bool leaf) {
    for (std::size_t i = b; i < e; ++i) {
      tree_.by_lo[i] = entries_[i].id;
      if (cache_) tree_.lo[i] = entries_[i].span.lo;
    }
    if (!leaf) std::sort(entries_ + b, entries_ + e, hi_greater);
    for (std::size_t i = b; i < e; ++i) {
      tree_.by_hi[i] = entries_[i].id;
      if (cache_) tree_.hi[i] = entries_[i].span.hi;
    }
  }

  SpanEntry* entries_;
  IntervalTree& tree_;
  bool cache_;
};

// Cached ranges: min of by_lo[pos], max of by_hi[pos].
struct CachedKeys {
  const IntervalTree& tree;
  float lo(std::size_t pos) const { return tree.lo[pos]; }
  float hi(std::size_t pos) const { return tree.hi[pos]; }
};

// Ranges recomputed from the cells' vertices.
template <class Spans>
struct MeshKeys {
  const IntervalTree& tree;
  const Spans& spans;
  float lo(std::size_t pos) const { return round_down(spans(tree.by_lo[pos]).lo); }
  float hi(std::size_t pos) const { return round_up(spans(tree.by_hi[pos]).hi); }
};

template <class Keys, class Spans>
class IntervalSearch {
 public:
  IntervalSearch(const IntervalTree& tree, Keys keys, const Spans& spans, bool exact, double value, ActiveBits* bits)
      : tree_(tree), keys_(keys), spans_(spans), exact_(exact), v_(value), bits_(bits) {}

  std::size_t run(QueryStats& stats) {
    for (std::int32_t index = 0; index >= 0;) {
      const IntervalNode& node = tree_.nodes[static_cast<std::size_t>(index)];
      ++nodes_;
      if (node.leaf) {
        scan_leaf(node);
        break;
      }
      if (v_ < node.center) {
        // Every cell here has max > centre > v: those with min <= v are active.
        for (std::size_t pos = node.begin; pos < node.end; ++pos) {
          ++tested_;
          if (keys_.lo(pos) > v_) break;
          report(tree_.by_lo[pos]);
        }
        index = node.left;
      } else {
        // Every cell here has min <= centre <= v: those with max > v are active.
        for (std::size_t pos = node.begin; pos < node.end; ++pos) {
          ++tested_;
          if (keys_.hi(pos) <= v_) break;
          report(tree_.by_hi[pos]);
        }
        index = node.right;
      }
    }
    stats.nodes_visited += nodes_;
    stats.cells_tested += tested_;
    stats.cells_visited += tested_;
    stats.cells_active += found_;
    return found_;
  }

 private:
  void scan_leaf(const IntervalNode& node) {
    for (std::size_t pos = node.begin; pos < node.end; ++pos) {
      ++tested_;
      if (keys_.lo(pos) > v_) break;
      if (v_ < keys_.hi(pos)) report(tree_.by_lo[pos]);
    }
  }

  // A candidate in float terms; exact unless the rounded ranges are not.
  void report(std::uint32_t cell) {
    if (!exact_ && !spans_.active(cell, v_)) return;
    ++found_;
    if (bits_) bits_->set(cell);
  }

  const IntervalTree& tree_;
  Keys keys_;
  const Spans& spans_;
  bool exact_;
  double v_;
  ActiveBits* bits_;
  std::size_t nodes_ = 0, tested_ = 0, found_ = 0;
};

}  // namespace

IntervalTree build_interval_tree(std::vector<SpanEntry>& entries, bool cache) {
  IntervalTree tree;
  const std::size_t n = entries.size();
  tree.by_lo.resize(n);
  tree.by_hi.resize(n);
  if (cache) {
    tree.lo.resize(n);
    tree.hi.resize(n);
  }
  if (n == 0) return tree;
  tree.nodes = IntervalBuilder(entries, tree, cache).build(0, n);
  tree.nodes.shrink_to_fit();
  return tree;
}

std::size_t search_interval_tree(const IntervalTree& tree, const SpanValues& values, double value, ActiveBits* bits,
                                 QueryStats& stats) {
  if (tree.nodes.empty() || std::isnan(value)) return 0;
  return with_cell_spans(values, [&](const auto& spans) {
    using Spans = std::decay_t<decltype(spans)>;
    if (!tree.lo.empty()) {
      IntervalSearch<CachedKeys, Spans> search(tree, CachedKeys{tree}, spans, values.exact, value, bits);
      return search.run(stats);
    }
    IntervalSearch<MeshKeys<Spans>, Spans> search(tree, MeshKeys<Spans>{tree, spans}, spans, values.exact, value, bits);
    return search.run(stats);
  });
}

}  // namespace strata::filters
