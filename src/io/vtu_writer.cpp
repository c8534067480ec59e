#include "io/vtu_writer.hpp"

#include "io/vtk_cell_export.hpp"
#include "io/vtk_xml_writer.hpp"

namespace strata::io {
namespace {

using mesh::Association;

/// The global fields, plus — for a shell written cell for cell in its own order — the
/// structure its explicit wedges lose, as FieldData "ShellGrid" (mt, nr, r_inner, r_outer):
/// what lets a shell read back from the file be partitioned by its diamonds and radial
/// slabs (parallel/partition.hpp).
mesh::FieldSet field_data(const mesh::Mesh& mesh, const VtkCells& cells) {
  mesh::FieldSet out;
  for (const auto& field : mesh.fields().all())
    if (field.association == Association::Global) out.add(field);
  if (const auto* shell = std::get_if<mesh::ShellGrid>(&mesh.geometry()); shell && cells.source_cells.empty())
    out.add({"ShellGrid", Association::Global,
             DataArray::owned(std::vector<double>{static_cast<double>(shell->mt()), static_cast<double>(shell->nr()),
                                                  shell->r_inner(), shell->r_outer()})});
  return out;
}

VtkXmlWriter build_vtu(const mesh::Mesh& mesh, const VtuWriteOptions& options) {
  const VtkCells cells = export_cells(mesh);
  VtkXmlWriter writer("UnstructuredGrid", options);
  writer.open("UnstructuredGrid");
  write_field_data(writer, field_data(mesh, cells));
  writer.open("Piece", {{"NumberOfPoints", std::to_string(mesh.point_count())},
                        {"NumberOfCells", std::to_string(cells.cell_count())}});
  writer.open("PointData");
  for (const auto& field : mesh.fields().all())
    if (field.association == Association::Point) writer.data_array(field.name, field.data);
  writer.close();
  writer.open("CellData");
  for (const auto& field : mesh.fields().all())
    if (field.association == Association::Cell)
      writer.data_array(field.name, in_vtk_cell_order(field.data, cells.source_cells));
  writer.close();
  writer.open("Points");
  writer.data_array("Points", cells.points);
  writer.close();
  writer.open("Cells");
  writer.data_array("connectivity", cells.connectivity);
  writer.data_array("offsets", cells.offsets);
  writer.data_array("types", cells.types);
  writer.close();
  return writer;
}

}  // namespace

void write_vtu(const mesh::Mesh& mesh, const std::string& path, const VtuWriteOptions& options) {
  build_vtu(mesh, options).write_file(path);
}

std::string vtu_to_string(const mesh::Mesh& mesh, const VtuWriteOptions& options) {
  return build_vtu(mesh, options).to_string();
}

}  // namespace strata::io
