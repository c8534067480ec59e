// Element quality: per-cell metrics (cell_quality.hpp) as cell fields, with a histogram of
// each, so that bad elements can be found and coloured (seed 000, figure 10).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

/// Counts of values in `counts.size()` equal bins over [lo, hi] (hi falls in the last bin).
struct Histogram {
  double lo = 0, hi = 0;
  std::vector<std::size_t> counts;
};

/// The histogram of the finite values (NaN and infinities are left out) over their range.
/// Throws strata::Error for fewer than one bin.
Histogram histogram(std::span<const double> values, int bins);

/// The metric names, in the order quality() computes them: "volume", "aspect_ratio",
/// "scaled_jacobian", "min_dihedral_angle".
const std::vector<std::string>& quality_metric_names();

struct QualityOptions {
  std::vector<std::string> metrics;  ///< names from quality_metric_names(); empty = all
  int bins = 20;                     ///< histogram bins
};

struct MetricSummary {
  std::string name;
  std::size_t cells = 0;  ///< cells where the metric is finite
  double min = 0, max = 0, mean = 0;
  Histogram histogram;
};

struct QualityResult {
  /// A copy of the input (sharing its arrays: nothing is copied) with one Float64 cell
  /// field per metric.
  mesh::Mesh mesh;
  std::vector<MetricSummary> metrics;
};

QualityResult quality(const mesh::Mesh& input, const QualityOptions& options = {}, FilterReport* report = nullptr);

}  // namespace strata::filters
