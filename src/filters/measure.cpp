#include "filters/measure.hpp"

#include "mesh/cell_geometry.hpp"

namespace strata::filters {
namespace {

double sum_of_measures(const mesh::Mesh& m, int dimension) {
  return mesh::visit_cells(m, [&](const auto& source) {
    return reduce(
        IndexRange{0, source.cell_count()}, 0.0,
        [&](std::size_t begin, std::size_t end) {
          double sum = 0;
          mesh::Cell cell;
          for (std::size_t c = begin; c < end; ++c) {
            if (mesh::shape_info(source.shape(c)).dimension != dimension) continue;
            mesh::load_cell(source, c, cell);
            sum += mesh::cell_measure(cell.shape, cell.coordinates());
          }
          return sum;
        },
        std::plus<double>());
  });
}

}  // namespace

double surface_area(const mesh::Mesh& surface) { return sum_of_measures(surface, 2); }
double total_length(const mesh::Mesh& lines) { return sum_of_measures(lines, 1); }

}  // namespace strata::filters
