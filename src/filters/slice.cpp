#include "filters/slice.hpp"

#include "core/timer.hpp"
#include "filters/contour.hpp"
#include "filters/iso_surface.hpp"

namespace strata::filters {

mesh::Mesh append_surfaces(const std::vector<mesh::Mesh>& parts) {
  if (parts.size() == 1) return parts[0];
  std::vector<float> xyz;
  std::vector<std::int32_t> connectivity;
  std::optional<mesh::CellShape> shape;
  for (const auto& part : parts) {
    const auto& m = std::get<mesh::UnstructuredMesh>(part.geometry());
    if (m.cell_count() == 0) continue;
    if (shape && shape != m.single_shape()) fail("append: parts of different cell shapes");
    shape = m.single_shape();
    const auto base = static_cast<std::int32_t>(xyz.size() / 3);
    const auto p = m.points().to_vector<float>();
    xyz.insert(xyz.end(), p.begin(), p.end());
    for (std::int32_t id : m.connectivity().to_vector<std::int32_t>()) connectivity.push_back(base + id);
  }
  mesh::Mesh out(mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), shape.value_or(mesh::CellShape::Triangle),
                                        DataArray::owned(std::move(connectivity))));
  if (parts.empty()) return out;
  for (const auto& field : parts[0].fields().all()) {
    if (field.association == mesh::Association::Point) {
      std::vector<float> values;
      for (const auto& part : parts) {
        const auto v = part.fields().get(field.name).data.to_vector<float>();
        values.insert(values.end(), v.begin(), v.end());
      }
      out.add_field(
          {field.name, mesh::Association::Point, DataArray::owned(std::move(values), field.data.components())});
    } else if (field.association == mesh::Association::Cell) {
      out.add_field({field.name, mesh::Association::Cell, field.data.visit([&](auto view) {
                       using T = typename decltype(view)::value_type;
                       std::vector<T> values;
                       for (const auto& part : parts) {
                         const mesh::Field* f = part.fields().find(field.name, mesh::Association::Cell);
                         if (!f) fail("append: a part lacks the cell field '{}'", field.name);
                         const auto v = f->data.to_vector<T>();
                         values.insert(values.end(), v.begin(), v.end());
                       }
                       return DataArray::owned(std::move(values), field.data.components());
                     })});
    }
  }
  return out;
}

mesh::Mesh slice(const mesh::Mesh& input, const SliceOptions& options, FilterReport* report) {
  if (options.planes.empty()) fail("slice: no planes given");
  if (!options.cells.empty() && options.cells.size() != options.planes.size())
    fail("slice: {} cell lists for {} planes", options.cells.size(), options.planes.size());
  Stopwatch clock;
  IsoOptions iso;
  iso.values = {0.0};
  iso.normals = options.normals;
  CarriedFields carried = select_carried_fields(input, options.carry);
  iso.carry = std::move(carried.points);
  iso.carry_cells = std::move(carried.cells);
  iso.report_cut_cells = options.report_cut_cells;
  iso.report_blend = options.report_blend;
  std::vector<mesh::Mesh> parts;
  PointBlend blend;
  blend.input_points = input.point_count();
  std::vector<std::vector<std::uint32_t>> cut;
  std::size_t visited = 0;
  for (std::size_t k = 0; k < options.planes.size(); ++k) {
    const Plane plane = options.planes[k].unit();
    iso.use_cell_list = !options.cells.empty();
    if (iso.use_cell_list) iso.cells = options.cells[k];
    IsoScalars scalars;
    scalars.plane = plane;
    scalars.function = [plane](const Vec3d& p) { return plane.distance(p); };
    IsoStats stats;
    parts.push_back(extract_iso_surface(input, scalars, iso, &stats));
    visited += stats.cells_visited;
    if (options.report_cut_cells) cut.push_back(std::move(stats.cut_cells));
    if (options.report_blend) blend.append(stats.blend);  // append_surfaces keeps the parts' order
  }
  mesh::Mesh out = append_surfaces(parts);
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = visited;
    report->cut_cells = std::move(cut);
    if (options.report_blend) report->blend = std::move(blend);
  }
  return out;
}

}  // namespace strata::filters
