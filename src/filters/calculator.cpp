#include "filters/calculator.hpp"

#include "core/parallel.hpp"
#include "core/timer.hpp"
#include "filters/expression.hpp"

namespace strata::filters {
namespace {

// The fields of one association and the coordinates (of points, or of cell centres).
class MeshInputs final : public ExpressionInputs {
 public:
  MeshInputs(const mesh::Mesh& mesh, mesh::Association association) : mesh_(mesh), association_(association) {}

  std::size_t size() const override {
    return association_ == mesh::Association::Point ? mesh_.point_count() : mesh_.cell_count();
  }
  int components(std::string_view name) const override {
    if (coordinate(name) >= 0) return 1;
    const mesh::Field* f = mesh_.fields().find(name, association_);
    return f ? f->data.components() : 0;
  }
  std::vector<double> values(std::string_view name, int component) const override {
    if (const int axis = coordinate(name); axis >= 0) return coordinates(axis);
    const DataArray& data = mesh_.fields().find(name, association_)->data;
    std::vector<double> out(data.size());
    data.visit([&](auto view) {
      for_each(IndexRange{0, out.size()}, [&](std::size_t i) { out[i] = static_cast<double>(view(i, component)); });
    });
    return out;
  }

 private:
  static int coordinate(std::string_view name) {
    if (name == "coordsX") return 0;
    if (name == "coordsY") return 1;
    if (name == "coordsZ") return 2;
    return -1;
  }
  std::vector<double> coordinates(int axis) const {
    std::vector<double> out(size());
    mesh::visit_cells(mesh_, [&](const auto& source) {
      if (association_ == mesh::Association::Point) {
        for_each(IndexRange{0, out.size()}, [&](std::size_t i) { out[i] = source.point(static_cast<std::int64_t>(i))[axis]; });
        return;
      }
      for_each_chunk(IndexRange{0, out.size()}, [&](std::size_t begin, std::size_t end) {
        mesh::CellIds cell;
        for (std::size_t c = begin; c < end; ++c) {
          source.get(c, cell);
          double sum = 0;
          for (int k = 0; k < cell.count; ++k) sum += source.point(cell.ids[k])[axis];
          out[c] = cell.count ? sum / cell.count : 0.0;
        }
      });
    });
    return out;
  }

  const mesh::Mesh& mesh_;
  mesh::Association association_;
};

}  // namespace

mesh::Mesh calculate(const mesh::Mesh& input, const CalculatorOptions& options, FilterReport* report) {
  Stopwatch clock;
  if (options.association == mesh::Association::Global) fail("calculator: over points or cells, not global data");
  if (options.result.empty()) fail("calculator: the result needs a name");
  const std::size_t nc = options.expressions.size();
  if (nc < 1 || nc > static_cast<std::size_t>(kMaxComponents))
    fail("calculator: {} expressions; give 1 (a scalar) to {} (one per component)", nc, kMaxComponents);
  const MeshInputs inputs(input, options.association);
  std::vector<double> values(inputs.size() * nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const std::vector<double> component = Expression::parse(options.expressions[c]).evaluate(inputs);
    for (std::size_t i = 0; i < component.size(); ++i) values[i * nc + c] = component[i];
  }
  mesh::Mesh out = input;
  out.add_field({options.result, options.association, DataArray::owned(std::move(values), static_cast<int>(nc))});
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = input.cell_count();
  }
  return out;
}

}  // namespace strata::filters
