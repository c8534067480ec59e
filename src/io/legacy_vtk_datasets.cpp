#include "io/legacy_vtk_datasets.hpp"

#include <cmath>

#include "io/legacy_vtk_values.hpp"

namespace strata::io::legacy {

std::optional<Dataset> find_dataset(std::string_view name) {
  constexpr std::pair<std::string_view, Dataset> kNames[] = {
      {"UNSTRUCTURED_GRID", Dataset::UnstructuredGrid}, {"STRUCTURED_POINTS", Dataset::StructuredPoints},
      {"STRUCTURED_GRID", Dataset::StructuredGrid},     {"RECTILINEAR_GRID", Dataset::RectilinearGrid},
      {"POLYDATA", Dataset::PolyData}};
  for (const auto& [word, dataset] : kNames)
    if (keyword_equals(name, word)) return dataset;
  return std::nullopt;
}

std::array<std::int64_t, 3> read_dimensions(HybridInput& in) {
  std::array<std::int64_t, 3> dims{};
  for (auto& n : dims) {
    const std::size_t pos = in.token_start();
    n = in.number<std::int64_t>("DIMENSIONS");
    if (n < 1 || n > (std::int64_t{1} << 30)) in.error_at(pos, "DIMENSIONS must be 1 to 2^30 points per axis, not {}", n);
  }
  return dims;
}

Vec3d read_triple(HybridInput& in, std::string_view what) {
  std::array<double, 3> v{};
  for (double& x : v) {
    const std::size_t pos = in.token_start();
    x = in.number<double>(what);
    if (!std::isfinite(x)) in.error_at(pos, "{} must be finite, not {}", what, x);
  }
  return {v[0], v[1], v[2]};
}

DataArray read_coordinates(HybridInput& in, std::string_view what) {
  const auto n = in.number<std::uint64_t>(what);
  const ValueType type = read_value_type(in, what);
  if (type.string || type.bit) in.error("{} cannot be of type {}", what, type.name);
  start_binary_block(in);
  DataArray values = read_array(in, type, n, 1, what);
  skip_metadata(in, 1);
  const DType real = type.file == DType::Float32 ? DType::Float32 : DType::Float64;
  return values.dtype() == real ? values : values.visit([&](auto view) {
    std::vector<double> out(view.size());
    for (std::size_t i = 0; i < view.size(); ++i) out[i] = static_cast<double>(view(i));
    return DataArray::owned(std::move(out));
  });
}

std::optional<PolySection> find_poly_section(std::string_view keyword) {
  constexpr std::pair<std::string_view, PolySection> kNames[] = {{"VERTICES", PolySection::Verts},
                                                                 {"LINES", PolySection::Lines},
                                                                 {"POLYGONS", PolySection::Polys},
                                                                 {"TRIANGLE_STRIPS", PolySection::Strips}};
  for (const auto& [word, section] : kNames)
    if (keyword_equals(keyword, word)) return section;
  return std::nullopt;
}

std::size_t split_poly_cells(HybridInput& in, const std::array<CellArrays, 4>& sections, CellArrays& out,
                             std::vector<std::size_t>& origin) {
  constexpr std::string_view kNames[] = {"VERTICES", "LINES", "POLYGONS", "TRIANGLE_STRIPS"};
  std::size_t cell = 0;
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const CellArrays& cells = sections[s];
    for (std::size_t i = 0; i + 1 < cells.offsets.size(); ++i, ++cell) {
      const auto begin = static_cast<std::size_t>(cells.offsets[i]), end = static_cast<std::size_t>(cells.offsets[i + 1]);
      const std::span<const std::int64_t> ids(cells.connectivity.data() + begin, end - begin);
      if (!add_poly_cell(static_cast<PolySection>(s), ids, cell, out, origin))
        in.error("{}: cell {} has {} points, too few", kNames[s], i, ids.size());
    }
  }
  return cell;
}

}  // namespace strata::io::legacy
