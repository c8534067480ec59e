#include "filters/recenter.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "core/timer.hpp"

namespace strata::filters {
namespace {

// Float64 stays Float64; everything else averages into Float32.
DataArray averaged(std::vector<double> sums, const std::vector<std::uint32_t>& counts, int nc, DType like) {
  const std::size_t n = counts.size();
  auto finish = [&]<class T>(T) {
    std::vector<T> out(n * static_cast<std::size_t>(nc));
    for_each(IndexRange{0, n}, [&](std::size_t i) {
      const double w = counts[i] ? 1.0 / counts[i] : 0.0;
      for (int c = 0; c < nc; ++c) out[i * nc + c] = static_cast<T>(sums[i * nc + c] * w);
    });
    return DataArray::owned(std::move(out), nc);
  };
  return like == DType::Float64 ? finish(double{}) : finish(float{});
}

// The distinct ids of a cell (a degenerate cell may name a point twice).
int distinct_ids(const mesh::CellIds& cell, std::array<std::int64_t, mesh::kMaxCellVertices>& out) {
  int n = 0;
  for (int k = 0; k < cell.count; ++k)
    if (std::find(out.begin(), out.begin() + n, cell.ids[k]) == out.begin() + n) out[n++] = cell.ids[k];
  return n;
}

bool wanted(const mesh::Field& field, mesh::Association from, const std::vector<std::string>& names) {
  if (field.association != from) return false;
  return std::find(names.begin(), names.end(), "*") != names.end() ||
         std::find(names.begin(), names.end(), field.name) != names.end();
}

mesh::Mesh recenter(const mesh::Mesh& input, const RecenterOptions& options, FilterReport* report,
                    mesh::Association from) {
  Stopwatch clock;
  const mesh::Association to = from == mesh::Association::Cell ? mesh::Association::Point : mesh::Association::Cell;
  for (const auto& name : options.fields)
    if (name != "*" && !input.fields().find(name, from))
      fail("no {} field named '{}' (fields present: {})", association_name(from), name, input.fields().describe());
  mesh::Mesh out(input.geometry());
  for (const auto& field : input.fields().all()) {
    if (!wanted(field, from, options.fields)) {
      out.add_field(field);
      continue;
    }
    if (options.keep_source) out.add_field(field);
    DataArray values = from == mesh::Association::Cell ? cell_values_at_points(input, field.data)
                                                       : point_values_at_cells(input, field.data);
    out.add_field({field.name, to, std::move(values)});
  }
  for (const auto& array : input.fields().set_aside()) out.fields().set_aside(array);
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = input.cell_count();
  }
  return out;
}

}  // namespace

DataArray cell_values_at_points(const mesh::Mesh& mesh, const DataArray& cell_values) {
  const int nc = cell_values.components();
  const std::size_t points = mesh.point_count();
  std::vector<double> sums(points * static_cast<std::size_t>(nc));
  std::vector<std::uint32_t> counts(points);
  cell_values.visit([&](auto values) {
    mesh::visit_cells(mesh, [&](const auto& source) {
      mesh::CellIds cell;
      std::array<std::int64_t, mesh::kMaxCellVertices> ids;
      for (std::size_t c = 0; c < source.cell_count(); ++c) {
        source.get(c, cell);
        const int n = distinct_ids(cell, ids);
        for (int k = 0; k < n; ++k) {
          const auto p = static_cast<std::size_t>(ids[k]);
          ++counts[p];
          for (int j = 0; j < nc; ++j) sums[p * nc + j] += static_cast<double>(values(c, j));
        }
      }
    });
  });
  return averaged(std::move(sums), counts, nc, cell_values.dtype());
}

DataArray point_values_at_cells(const mesh::Mesh& mesh, const DataArray& point_values) {
  const int nc = point_values.components();
  const std::size_t cells = mesh.cell_count();
  std::vector<double> sums(cells * static_cast<std::size_t>(nc));
  std::vector<std::uint32_t> counts(cells);
  point_values.visit([&](auto values) {
    mesh::visit_cells(mesh, [&](const auto& source) {
      for_each_chunk(IndexRange{0, cells}, [&](std::size_t begin, std::size_t end) {
        mesh::CellIds cell;
        for (std::size_t c = begin; c < end; ++c) {
          source.get(c, cell);
          counts[c] = static_cast<std::uint32_t>(cell.count);
          for (int k = 0; k < cell.count; ++k)
            for (int j = 0; j < nc; ++j)
              sums[c * nc + j] += static_cast<double>(values(static_cast<std::size_t>(cell.ids[k]), j));
        }
      });
    });
  });
  return averaged(std::move(sums), counts, nc, point_values.dtype());
}

mesh::Mesh cell_to_point(const mesh::Mesh& input, const RecenterOptions& options, FilterReport* report) {
  return recenter(input, options, report, mesh::Association::Cell);
}

mesh::Mesh point_to_cell(const mesh::Mesh& input, const RecenterOptions& options, FilterReport* report) {
  return recenter(input, options, report, mesh::Association::Point);
}

}  // namespace strata::filters
