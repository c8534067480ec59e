#include "filters/span_kd_tree.hpp"

#include <algorithm>

#include "core/parallel.hpp"

namespace strata::filters {
namespace {

// Subtrees at least this large are built as separate tasks.
constexpr std::size_t kParallelSplit = std::size_t{1} << 15;

constexpr auto by_lo = [](const SpanEntry& a, const SpanEntry& b) { return a.span.lo < b.span.lo; };
constexpr auto by_hi = [](const SpanEntry& a, const SpanEntry& b) { return a.span.hi < b.span.hi; };

// Puts the median of [b, e) by this depth's key at the middle, then splits both halves.
void split(SpanEntry* b, SpanEntry* e, int depth) {
  const auto n = static_cast<std::size_t>(e - b);
  if (n <= kKdLeafSize) return;
  SpanEntry* m = b + n / 2;
  if (depth % 2 == 0)
    std::nth_element(b, m, e, by_lo);
  else
    std::nth_element(b, m, e, by_hi);
  if (n >= kParallelSplit) {
    parallel_invoke([&] { split(b, m, depth + 1); }, [&] { split(m + 1, e, depth + 1); });
  } else {
    split(b, m, depth + 1);
    split(m + 1, e, depth + 1);
  }
}

// A node's ranges read from the cache.
struct KdCachedKeys {
  const FloatSpan* spans;
  FloatSpan operator()(std::size_t pos) const { return spans[pos]; }
};

// A node's ranges recomputed from its cell's vertices.
template <class Spans>
struct KdMeshKeys {
  const std::uint32_t* order;
  const Spans& spans;
  FloatSpan operator()(std::size_t pos) const { return round_outwards(spans(order[pos])); }
};

// One query: a walk down the implicit tree that prunes subtrees whose bounds exclude the
// value and takes whole subtrees whose bounds make every cell active without testing them.
template <class Keys, class Spans>
class KdSearch {
 public:
  KdSearch(const KdTree& tree, Keys keys, const Spans& spans, bool exact, double value, ActiveBits* bits)
      : order_(tree.order.data()), keys_(keys), spans_(spans), exact_(exact), v_(value), bits_(bits) {}

  std::size_t run(std::size_t n, QueryStats& stats) {
    visit(0, n, 0, {-INFINITY, INFINITY, -INFINITY, INFINITY});
    stats.nodes_visited += nodes_;
    stats.cells_tested += tested_;
    stats.cells_visited += tested_ + taken_;
    stats.cells_active += found_;
    return found_;
  }

 private:
  // What the splits above a node tell about its cells' ranges (inclusive bounds).
  struct Bounds {
    float lo_min, lo_max, hi_min, hi_max;
  };

  bool may_hit(const Bounds& b) const { return b.lo_min <= v_ && v_ < b.hi_max; }
  bool inside(const Bounds& b) const { return b.lo_max <= v_ && v_ < b.hi_min; }

  void visit(std::size_t b, std::size_t e, int depth, Bounds bounds) {
    ++nodes_;
    if (inside(bounds)) return report_all(b, e);
    if (e - b <= kKdLeafSize) {
      for (std::size_t pos = b; pos < e; ++pos) test(pos, keys_(pos));
      return;
    }
    const std::size_t m = b + (e - b) / 2;
    const FloatSpan s = keys_(m);
    test(m, s);
    Bounds left = bounds, right = bounds;
    if (depth % 2 == 0) {
      left.lo_max = std::min(left.lo_max, s.lo);
      right.lo_min = std::max(right.lo_min, s.lo);
    } else {
      left.hi_max = std::min(left.hi_max, s.hi);
      right.hi_min = std::max(right.hi_min, s.hi);
    }
    if (may_hit(left)) visit(b, m, depth + 1, left);
    if (may_hit(right)) visit(m + 1, e, depth + 1, right);
  }

  void test(std::size_t pos, FloatSpan s) {
    ++tested_;
    if (is_active(s.lo, s.hi, v_) && (exact_ || spans_.active(order_[pos], v_))) report(pos);
  }

  void report(std::size_t pos) {
    ++found_;
    if (bits_) bits_->set(order_[pos]);
  }

  // Every cell of [b, e) is a candidate; with exact ranges each one is active.
  void report_all(std::size_t b, std::size_t e) {
    if (!exact_) {
      for (std::size_t pos = b; pos < e; ++pos) test(pos, keys_(pos));
      return;
    }
    found_ += e - b;
    taken_ += e - b;
    if (bits_)
      for (std::size_t pos = b; pos < e; ++pos) bits_->set(order_[pos]);
  }

  const std::uint32_t* order_;
  Keys keys_;
  const Spans& spans_;
  bool exact_;
  double v_;
  ActiveBits* bits_;
  std::size_t nodes_ = 0, tested_ = 0, taken_ = 0, found_ = 0;
};

}  // namespace

KdTree build_kd_tree(std::vector<SpanEntry>& entries, bool cache) {
  split(entries.data(), entries.data() + entries.size(), 0);
  KdTree tree;
  tree.order.resize(entries.size());
  if (cache) tree.spans.resize(entries.size());
  for_each(IndexRange{0, entries.size()}, [&](std::size_t i) {
    tree.order[i] = entries[i].id;
    if (cache) tree.spans[i] = entries[i].span;
  });
  return tree;
}

std::size_t search_kd_tree(const KdTree& tree, const SpanValues& values, double value, ActiveBits* bits,
                           QueryStats& stats) {
  if (tree.order.empty() || std::isnan(value)) return 0;
  return with_cell_spans(values, [&](const auto& spans) {
    using Spans = std::decay_t<decltype(spans)>;
    if (!tree.spans.empty()) {
      KdSearch<KdCachedKeys, Spans> search(tree, KdCachedKeys{tree.spans.data()}, spans, values.exact, value, bits);
      return search.run(tree.order.size(), stats);
    }
    KdSearch<KdMeshKeys<Spans>, Spans> search(tree, KdMeshKeys<Spans>{tree.order.data(), spans}, spans, values.exact, value,
                                            bits);
    return search.run(tree.order.size(), stats);
  });
}

}  // namespace strata::filters
