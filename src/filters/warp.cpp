#include "filters/warp.hpp"

#include "core/parallel.hpp"
#include "core/timer.hpp"
#include "filters/cell_subset.hpp"

namespace strata::filters {
namespace {

template <class Real>
DataArray moved_points(const ArrayView<Real> points, const DataArray& vectors, double scale) {
  const std::size_t n = points.size();
  std::vector<Real> out(3 * n);
  vectors.visit([&](auto v) {
    const int nc = v.components();
    for_each(IndexRange{0, n}, [&](std::size_t i) {
      for (int c = 0; c < 3; ++c) {
        const double d = c < nc ? static_cast<double>(v(i, c)) : 0.0;
        out[3 * i + c] = static_cast<Real>(static_cast<double>(points(i, c)) + scale * d);
      }
    });
  });
  return DataArray::owned(std::move(out), 3);
}

}  // namespace

mesh::Mesh warp_by_vector(const mesh::Mesh& input, const WarpOptions& options, FilterReport* report) {
  Stopwatch clock;
  const mesh::Field* field = input.fields().find(options.vector, mesh::Association::Point);
  if (!field)
    fail("warp: no point field named '{}' (fields present: {})", options.vector, input.fields().describe());
  if (field->data.components() != 2 && field->data.components() != 3)
    fail("warp: '{}' has {} components; a displacement has 2 or 3", options.vector, field->data.components());
  // An implicit grid becomes explicit cells first (its points move apart).
  const mesh::Mesh explicit_input =
      std::holds_alternative<mesh::UnstructuredMesh>(input.geometry()) ? input : extract_cells(input);
  const auto& cells = std::get<mesh::UnstructuredMesh>(explicit_input.geometry());
  const DataArray& vectors = explicit_input.fields().get(options.vector).data;
  DataArray points = cells.points().dtype() == DType::Float64
                         ? moved_points(cells.points().view<double>(), vectors, options.scale)
                         : moved_points(cells.points().view<float>(), vectors, options.scale);
  mesh::Mesh out(cells.single_shape()
                     ? mesh::UnstructuredMesh(std::move(points), *cells.single_shape(), cells.connectivity())
                     : mesh::UnstructuredMesh(std::move(points), cells.shapes(), cells.offsets(), cells.connectivity()));
  for (const auto& f : explicit_input.fields().all()) out.add_field(f);
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = input.cell_count();
  }
  return out;
}

}  // namespace strata::filters
