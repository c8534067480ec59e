#include "filters/threshold.hpp"

#include <cmath>

#include "core/timer.hpp"
#include "filters/boundary.hpp"
#include "filters/cell_subset.hpp"
#include "filters/surface_output.hpp"

namespace strata::filters {
namespace {

const mesh::Field& checked_field(const mesh::Mesh& input, const ThresholdOptions& options) {
  const mesh::Field& field = input.fields().get(options.field);
  if (field.association == mesh::Association::Global)
    fail("threshold: '{}' is a global field; thresholds need a point or cell field", field.name);
  if (options.component < -1 || options.component >= field.data.components())
    fail("threshold: field '{}' has {} components, no component {}", field.name, field.data.components(),
         options.component);
  if (!(options.lo <= options.hi)) fail("threshold: empty range [{}, {}]", options.lo, options.hi);
  return field;
}

// Tuple i of a view as one number: a component, or the magnitude.
template <class View>
double value_at(const View& view, std::size_t i, int component) {
  if (component >= 0) return static_cast<double>(view(i, component));
  double sum = 0;
  for (int c = 0; c < view.components(); ++c) sum += static_cast<double>(view(i, c)) * static_cast<double>(view(i, c));
  return std::sqrt(sum);
}

void finish(FilterReport* report, const Stopwatch& clock, const mesh::Mesh& input) {
  if (!report) return;
  report->seconds = clock.seconds();
  report->cells_visited = input.cell_count();
}

}  // namespace

std::vector<std::uint8_t> threshold_mask(const mesh::Mesh& input, const ThresholdOptions& options) {
  const mesh::Field& field = checked_field(input, options);
  const double lo = options.lo, hi = options.hi;
  auto in_range = [&](double v) { return v >= lo && v <= hi; };  // false for NaN
  std::vector<std::uint8_t> keep(input.cell_count());
  field.data.visit([&](auto view) {
    if (field.association == mesh::Association::Cell) {
      for_each(IndexRange{0, keep.size()},
               [&](std::size_t c) { keep[c] = in_range(value_at(view, c, options.component)); });
      return;
    }
    mesh::visit_cells(input, [&](const auto& source) {
      for_each(IndexRange{0, keep.size()}, [&](std::size_t c) {
        mesh::CellIds ids;
        source.get(c, ids);
        int inside = 0;
        double sum = 0;
        for (int k = 0; k < ids.count; ++k) {
          const double v = value_at(view, static_cast<std::size_t>(ids.ids[k]), options.component);
          inside += in_range(v);
          sum += v;
        }
        switch (options.criterion) {
          case ThresholdOptions::AllPoints:
            keep[c] = ids.count > 0 && inside == ids.count;
            break;
          case ThresholdOptions::AnyPoint:
            keep[c] = inside > 0;
            break;
          case ThresholdOptions::CellAverage:
            keep[c] = ids.count > 0 && in_range(sum / ids.count);
            break;
        }
      });
    });
  });
  return keep;
}

mesh::Mesh threshold_cells(const mesh::Mesh& input, const ThresholdOptions& options, FilterReport* report) {
  Stopwatch clock;
  mesh::Mesh out = extract_cells(input, threshold_mask(input, options));
  finish(report, clock, input);
  return out;
}

mesh::Mesh threshold(const mesh::Mesh& input, const ThresholdOptions& options, FilterReport* report) {
  Stopwatch clock;
  mesh::Mesh out;
  if (input.dimension() < 3) {
    out = threshold_cells(input, options);
    if (options.normals) add_vertex_normals(out);
  } else {
    out = boundary(input, {.normals = options.normals}, nullptr, threshold_mask(input, options));
  }
  finish(report, clock, input);
  return out;
}

}  // namespace strata::filters
