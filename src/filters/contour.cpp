#include "filters/contour.hpp"

#include <algorithm>

#include "core/timer.hpp"
#include "filters/iso_surface.hpp"
#include "filters/recenter.hpp"
#include "filters/span_index.hpp"

namespace strata::filters {

CarriedFields select_carried_fields(const mesh::Mesh& input, const std::vector<std::string>& names) {
  CarriedFields out;
  const bool all = std::find(names.begin(), names.end(), "*") != names.end();
  for (const auto& f : input.fields().all()) {
    if (!all && std::find(names.begin(), names.end(), f.name) == names.end()) continue;
    if (f.association == mesh::Association::Point) out.points.push_back(&f);
    if (f.association == mesh::Association::Cell) out.cells.push_back(&f);
  }
  for (const auto& name : names)
    if (name != "*" && !input.fields().find(name, mesh::Association::Point) &&
        !input.fields().find(name, mesh::Association::Cell))
      fail("no point or cell field named '{}' to carry (fields present: {})", name, input.fields().describe());
  return out;
}

mesh::Mesh contour(const mesh::Mesh& input, const ContourOptions& options, FilterReport* report,
                   const SpanIndex* index) {
  const mesh::Field& field = input.fields().get(options.field);
  if (field.association == mesh::Association::Cell && !input.fields().find(options.field, mesh::Association::Point)) {
    // A cell field is contoured as ParaView would after "Cell Data to Point Data".
    mesh::Mesh at_points = input;
    at_points.add_field({field.name, mesh::Association::Point, cell_values_at_points(input, field.data)});
    return contour(at_points, options, report, nullptr);
  }
  if (field.association != mesh::Association::Point)
    fail("contour: '{}' is a {} field; contours need a point field", field.name, association_name(field.association));
  if (options.component < 0 || options.component >= field.data.components())
    fail("contour: field '{}' has {} components, no component {}", field.name, field.data.components(),
         options.component);
  if (options.values.empty()) fail("contour: no isovalues given");

  FilterReport local;
  FilterReport& r = report ? *report : local;
  const auto [lo, hi] = mesh::value_range(field.data, options.component);
  for (double v : options.values)
    if (!(v >= lo && v <= hi))
      r.warnings.push_back(fmt::format("isovalue {} is outside the range [{}, {}] of '{}'", v, lo, hi, field.name));

  Stopwatch clock;
  IsoScalars scalars{&field.data, options.component, {}, {}};
  IsoOptions iso;
  iso.values = options.values;
  iso.normals = options.normals;
  iso.seam_keys = options.seam_keys;
  CarriedFields carried = select_carried_fields(input, options.carry);
  iso.carry = std::move(carried.points);
  iso.carry_cells = std::move(carried.cells);
  if (std::find(iso.carry.begin(), iso.carry.end(), &field) == iso.carry.end())
    iso.carry.insert(iso.carry.begin(), &field);
  // With an index, only the cells it reports active, in ascending order: the same cells
  // as the full scan finds active, met in the same order, so the same triangles.
  std::vector<std::uint32_t> active;
  if (index) {
    index->check_matches(input, options.field, options.component);
    QueryStats query;
    index->query(options.values, active, &query);
    iso.cells = active;
    iso.use_cell_list = true;
    r.cells_tested = query.cells_tested;
  } else if (options.cells) {
    iso.cells = *options.cells;
    iso.use_cell_list = true;
  }
  iso.report_cut_cells = options.report_cut_cells;
  iso.report_blend = options.report_blend;
  IsoStats stats;
  mesh::Mesh out = extract_iso_surface(input, scalars, iso, &stats);
  r.seconds = clock.seconds();
  r.cells_visited = stats.cells_visited;
  if (options.report_cut_cells) r.cut_cells = {std::move(stats.cut_cells)};
  if (options.report_blend) r.blend = std::move(stats.blend);
  return out;
}

}  // namespace strata::filters
