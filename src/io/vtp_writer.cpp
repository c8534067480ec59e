#include "io/vtp_writer.hpp"

#include <array>

#include "core/parallel.hpp"
#include "io/array_ops.hpp"
#include "io/vtk_cell_export.hpp"
#include "io/vtk_xml_writer.hpp"

namespace strata::io {
namespace {

using mesh::Association;
using mesh::CellShape;

// PolyData's cell sections, in the order VTK numbers their cells.
constexpr std::array<const char*, 3> kSections = {"Verts", "Lines", "Polys"};

struct PolySections {
  std::array<DataArray, 3> connectivity, offsets;  // per section, VTK's end offsets
  std::array<std::size_t, 3> counts{};
  std::vector<std::size_t> order;  // VTK cell -> mesh cell
};

template <class Id>
PolySections split_sections(const VtkCells& cells) {
  const auto types = cells.types.view<std::uint8_t>();
  const auto connectivity = cells.connectivity.view<Id>();
  const auto ends = cells.offsets.view<Id>();
  const std::size_t n = cells.cell_count();
  std::array<std::vector<std::size_t>, 3> members;
  for (std::size_t i = 0; i < n; ++i) {
    const auto shape = static_cast<CellShape>(types(i));
    const int dimension = mesh::shape_info(shape).dimension;
    if (dimension > 2)
      fail("a .vtp holds points, lines and surfaces; cell {} is a {} (write a .vtu instead)", i,
           mesh::shape_info(shape).name);
    members[static_cast<std::size_t>(dimension)].push_back(i);
  }
  PolySections out;
  for (std::size_t s = 0; s < 3; ++s) {
    std::vector<Id> ids, offsets(members[s].size());
    for (std::size_t k = 0; k < members[s].size(); ++k) {
      const std::size_t cell = members[s][k];
      const auto begin = static_cast<std::size_t>(cell == 0 ? 0 : ends(cell - 1));
      const auto end = static_cast<std::size_t>(ends(cell));
      for (std::size_t j = begin; j < end; ++j) ids.push_back(connectivity(j));
      offsets[k] = static_cast<Id>(ids.size());
    }
    out.connectivity[s] = DataArray::owned(std::move(ids));
    out.offsets[s] = DataArray::owned(std::move(offsets));
    out.counts[s] = members[s].size();
    for (std::size_t cell : members[s])
      out.order.push_back(cells.source_cells.empty() ? cell : cells.source_cells[cell]);
  }
  return out;
}

VtkXmlWriter build_vtp(const mesh::Mesh& mesh, const VtuWriteOptions& options) {
  const VtkCells cells = export_cells(mesh);
  const PolySections sections = cells.connectivity.dtype() == DType::Int32 ? split_sections<std::int32_t>(cells)
                                                                           : split_sections<std::int64_t>(cells);
  VtkXmlWriter writer("PolyData", options);
  writer.open("PolyData");
  write_field_data(writer, mesh.fields());
  writer.open("Piece", {{"NumberOfPoints", std::to_string(mesh.point_count())},
                        {"NumberOfVerts", std::to_string(sections.counts[0])},
                        {"NumberOfLines", std::to_string(sections.counts[1])},
                        {"NumberOfStrips", "0"},
                        {"NumberOfPolys", std::to_string(sections.counts[2])}});
  writer.open("PointData");
  for (const auto& field : mesh.fields().all())
    if (field.association == Association::Point) writer.data_array(field.name, field.data);
  writer.close();
  writer.open("CellData");
  for (const auto& field : mesh.fields().all())
    if (field.association == Association::Cell)
      writer.data_array(field.name, gather_tuples(field.data, sections.order));
  writer.close();
  writer.open("Points");
  writer.data_array("Points", cells.points);
  writer.close();
  for (std::size_t s = 0; s < 3; ++s) {
    writer.open(kSections[s]);
    writer.data_array("connectivity", sections.connectivity[s]);
    writer.data_array("offsets", sections.offsets[s]);
    writer.close();
    if (s == 1) {  // VTK's order: Verts, Lines, Strips, Polys
      writer.open("Strips");
      writer.data_array("connectivity", sections.connectivity[s].dtype() == DType::Int32
                                            ? DataArray::owned(std::vector<std::int32_t>{})
                                            : DataArray::owned(std::vector<std::int64_t>{}));
      writer.data_array("offsets", sections.offsets[s].dtype() == DType::Int32
                                       ? DataArray::owned(std::vector<std::int32_t>{})
                                       : DataArray::owned(std::vector<std::int64_t>{}));
      writer.close();
    }
  }
  return writer;
}

}  // namespace

void write_vtp(const mesh::Mesh& mesh, const std::string& path, const VtuWriteOptions& options) {
  build_vtp(mesh, options).write_file(path);
}

std::string vtp_to_string(const mesh::Mesh& mesh, const VtuWriteOptions& options) {
  return build_vtp(mesh, options).to_string();
}

}  // namespace strata::io
