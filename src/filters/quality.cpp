#include "filters/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/timer.hpp"
#include "filters/cell_quality.hpp"

namespace strata::filters {
namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  double sum = 0;
  std::size_t count = 0;
  Range operator+(const Range& o) const {
    return {std::min(lo, o.lo), std::max(hi, o.hi), sum + o.sum, count + o.count};
  }
};

Range finite_range(std::span<const double> values) {
  return reduce(
      IndexRange{0, values.size()}, Range{},
      [&](std::size_t begin, std::size_t end) {
        Range r;
        for (std::size_t i = begin; i < end; ++i) {
          if (!std::isfinite(values[i])) continue;
          r.lo = std::min(r.lo, values[i]);
          r.hi = std::max(r.hi, values[i]);
          r.sum += values[i];
          ++r.count;
        }
        return r;
      },
      [](const Range& a, const Range& b) { return a + b; });
}

// Which metrics to compute, as indices into quality_metric_names().
std::vector<int> selected_metrics(const QualityOptions& options) {
  const auto& names = quality_metric_names();
  std::vector<int> out;
  if (options.metrics.empty())
    for (int m = 0; m < static_cast<int>(names.size()); ++m) out.push_back(m);
  for (const std::string& name : options.metrics) {
    const auto at = std::find(names.begin(), names.end(), name);
    if (at == names.end())
      fail("quality: unknown metric '{}' (known: volume, aspect_ratio, scaled_jacobian, min_dihedral_angle)", name);
    out.push_back(static_cast<int>(at - names.begin()));
  }
  return out;
}

double metric(const CellQuality& q, int m) {
  switch (m) {
    case 0:
      return q.volume;
    case 1:
      return q.aspect_ratio;
    case 2:
      return q.scaled_jacobian;
    default:
      return q.min_dihedral_angle;
  }
}

}  // namespace

Histogram histogram(std::span<const double> values, int bins) {
  if (bins < 1) fail("histogram: {} bins (need at least 1)", bins);
  const Range range = finite_range(values);
  Histogram h;
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  if (range.count == 0) return h;
  h.lo = range.lo;
  h.hi = range.hi;
  const double width = (h.hi - h.lo) / bins;
  using Counts = std::vector<std::size_t>;
  h.counts = reduce(
      IndexRange{0, values.size()}, Counts(static_cast<std::size_t>(bins), 0),
      [&](std::size_t begin, std::size_t end) {
        Counts local(static_cast<std::size_t>(bins), 0);
        for (std::size_t i = begin; i < end; ++i) {
          if (!std::isfinite(values[i])) continue;
          const int bin = width > 0 ? static_cast<int>((values[i] - h.lo) / width) : 0;
          ++local[static_cast<std::size_t>(std::clamp(bin, 0, bins - 1))];
        }
        return local;
      },
      [](Counts a, const Counts& b) {
        for (std::size_t k = 0; k < a.size(); ++k) a[k] += b[k];
        return a;
      });
  return h;
}

const std::vector<std::string>& quality_metric_names() {
  static const std::vector<std::string> names = {"volume", "aspect_ratio", "scaled_jacobian", "min_dihedral_angle"};
  return names;
}

QualityResult quality(const mesh::Mesh& input, const QualityOptions& options, FilterReport* report) {
  const std::vector<int> metrics = selected_metrics(options);
  if (options.bins < 1) fail("quality: {} histogram bins (need at least 1)", options.bins);
  Stopwatch clock;
  std::vector<std::vector<double>> values(metrics.size(), std::vector<double>(input.cell_count()));
  mesh::for_each_cell(input, [&](std::size_t c, const mesh::Cell& cell) {
    const CellQuality q = cell_quality(cell.shape, cell.coordinates());
    for (std::size_t m = 0; m < metrics.size(); ++m) values[m][c] = metric(q, metrics[m]);
  });
  QualityResult out{input, {}};
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    const Range range = finite_range(values[m]);
    MetricSummary summary{
        quality_metric_names()[metrics[m]], range.count, range.lo, range.hi, range.count ? range.sum / range.count : 0,
        histogram(values[m], options.bins)};
    if (!range.count) summary.min = summary.max = 0;
    out.metrics.push_back(std::move(summary));
    out.mesh.add_field({out.metrics.back().name, mesh::Association::Cell, DataArray::owned(std::move(values[m]))});
  }
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = input.cell_count();
  }
  return out;
}

}  // namespace strata::filters
