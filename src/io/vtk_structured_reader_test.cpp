#include "io/vtk_structured_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "io/test_files.hpp"

namespace strata::io {
namespace vtk_structured_reader_test {

namespace fs = std::filesystem;
using mesh::Association;
using mesh::CellShape;

fs::path test_folder() { return test_files::test_folder("strata_structured_test"); }

using test_files::write_text;

std::string vtk_file(const std::string& type, const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"" + type + "\" version=\"1.0\" byte_order=\"LittleEndian\">\n" +
         body + "</VTKFile>\n";
}

std::string ascii_array(const std::string& name, const std::string& values, int components = 1,
                        const std::string& type = "Float64") {
  return "<DataArray type=\"" + type + "\" Name=\"" + name + "\" NumberOfComponents=\"" + std::to_string(components) +
         "\" format=\"ascii\">" + values + "</DataArray>\n";
}

// An ImageData piece of extent `extent` with point field "p" and cell field "c".
std::string image_piece(const std::string& extent, const std::string& p, const std::string& c) {
  return "<Piece Extent=\"" + extent + "\">\n<PointData>" + ascii_array("p", p) + "</PointData>\n<CellData>" +
         ascii_array("c", c) + "</CellData>\n</Piece>\n";
}

std::string expect_error(const std::string& path) {
  try {
    read_mesh(path);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << path << ": no error";
  return {};
}

TEST(StructuredReader, ImageDataIsAUniformGridPlacedByItsExtent) {
  const fs::path dir = test_folder();
  const std::string path = write_text(
      dir / "a.vti",
      vtk_file("ImageData", "<ImageData WholeExtent=\"1 2 0 1 0 1\" Origin=\"10 0 0\" Spacing=\"0.5 1 2\">\n" +
                                image_piece("1 2 0 1 0 1", "0 1 2 3 4 5 6 7", "42") + "</ImageData>\n"));
  const mesh::Mesh m = read_mesh(path);
  const auto* grid = std::get_if<mesh::UniformGrid>(&m.geometry());
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->origin(), (Vec3d{10.5, 0, 0}));  // the extent starts at index 1
  EXPECT_EQ(m.cell_count(), 1u);
  EXPECT_EQ(m.fields().find("p", Association::Point)->data.as_double(7), 7.0);
  EXPECT_EQ(m.fields().find("c", Association::Cell)->data.as_double(0), 42.0);
}

TEST(StructuredReader, FlatImageHasQuads) {
  const fs::path dir = test_folder();
  const std::string path = write_text(
      dir / "flat.vti", vtk_file("ImageData", "<ImageData WholeExtent=\"0 2 0 1 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n" +
                                                  image_piece("0 2 0 1 0 0", "0 1 2 3 4 5", "7 8") + "</ImageData>\n"));
  const mesh::Mesh m = read_mesh(path);
  ASSERT_TRUE(std::holds_alternative<mesh::StructuredGrid>(m.geometry()));
  EXPECT_EQ(m.single_shape(), CellShape::Quad);
  EXPECT_EQ(m.cell_count(), 2u);
  EXPECT_EQ(m.dimension(), 2);
}

TEST(StructuredReader, StructuredAndRectilinearGrids) {
  const fs::path dir = test_folder();
  const std::string points = "0 0 0  1 0 0  0 1 0  1 1 0  0 0 1  1 0 1  0 1 1  1 1.5 1";
  const std::string vts = write_text(
      dir / "a.vts",
      vtk_file("StructuredGrid", "<StructuredGrid WholeExtent=\"0 1 0 1 0 1\">\n<Piece Extent=\"0 1 0 1 0 1\">\n<Points>" +
                                     ascii_array("Points", points, 3, "Float32") + "</Points>\n</Piece>\n</StructuredGrid>\n"));
  const mesh::Mesh s = read_mesh(vts);
  const auto* grid = std::get_if<mesh::StructuredGrid>(&s.geometry());
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->points().dtype(), DType::Float32);
  EXPECT_EQ(s.bounds().hi.y, 1.5);
  const std::string vtr = write_text(
      dir / "a.vtr",
      vtk_file("RectilinearGrid", "<RectilinearGrid WholeExtent=\"0 2 0 1 0 0\">\n<Piece Extent=\"0 2 0 1 0 0\">\n<Coordinates>" +
                                      ascii_array("x", "0 1 3") + ascii_array("y", "0 2") + ascii_array("z", "5") +
                                      "</Coordinates>\n</Piece>\n</RectilinearGrid>\n"));
  const mesh::Mesh r = read_mesh(vtr);
  EXPECT_EQ(r.cell_count(), 2u);
  EXPECT_EQ(r.bounds().hi.x, 3.0);
  EXPECT_EQ(r.bounds().lo.z, 5.0);
}

TEST(StructuredReader, ParallelPiecesAreJoinedByExtent) {
  const fs::path dir = test_folder();
  // Two pieces along x sharing the points at i = 1; values are the point's (or cell's) id.
  write_text(dir / "p/p_0.vti",
             vtk_file("ImageData", "<ImageData WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n" +
                                       image_piece("0 1 0 1 0 1", "0 1 3 4 6 7 9 10", "0") + "</ImageData>\n"));
  write_text(dir / "p/p_1.vti",
             vtk_file("ImageData", "<ImageData WholeExtent=\"1 2 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n" +
                                       image_piece("1 2 0 1 0 1", "1 2 4 5 7 8 10 11", "1") + "</ImageData>\n"));
  const std::string index = vtk_file(
      "PImageData",
      "<PImageData WholeExtent=\"0 2 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
      "<Piece Extent=\"0 1 0 1 0 1\" Source=\"p/p_0.vti\"/>\n<Piece Extent=\"1 2 0 1 0 1\" Source=\"p/p_1.vti\"/>\n"
      "</PImageData>\n");
  const mesh::Mesh m = read_mesh(write_text(dir / "p.pvti", index));
  ASSERT_EQ(m.point_count(), 12u);
  ASSERT_EQ(m.cell_count(), 2u);
  const auto& p = m.fields().find("p", Association::Point)->data;
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(p.as_double(i), static_cast<double>(i));
  const auto& c = m.fields().find("c", Association::Cell)->data;
  EXPECT_EQ(c.as_double(0), 0.0);
  EXPECT_EQ(c.as_double(1), 1.0);
  // A piece missing: the grid has a gap.
  const std::string one = vtk_file(
      "PImageData", "<PImageData WholeExtent=\"0 2 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
                    "<Piece Extent=\"0 1 0 1 0 1\" Source=\"p/p_0.vti\"/>\n</PImageData>\n");
  EXPECT_NE(expect_error(write_text(dir / "gap.pvti", one)).find("lies in no piece"), std::string::npos);
  const std::string missing = vtk_file(
      "PImageData", "<PImageData WholeExtent=\"0 2 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
                    "<Piece Extent=\"0 1 0 1 0 1\" Source=\"p/nothing.vti\"/>\n</PImageData>\n");
  const std::string what = expect_error(write_text(dir / "missing.pvti", missing));
  EXPECT_NE(what.find("missing.pvti"), std::string::npos) << what;
  EXPECT_NE(what.find("piece 0 (p/nothing.vti)"), std::string::npos) << what;
}

TEST(StructuredReader, ExtentsThatDisagreeWithArraysAreErrors) {
  const fs::path dir = test_folder();
  const std::string short_array = write_text(
      dir / "short.vti",
      vtk_file("ImageData", "<ImageData WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n" +
                                image_piece("0 1 0 1 0 1", "0 1 2 3 4 5", "0") + "</ImageData>\n"));
  std::string what = expect_error(short_array);
  EXPECT_NE(what.find("short.vti"), std::string::npos) << what;
  EXPECT_NE(what.find("Name=\"p\""), std::string::npos) << what;
  const std::string outside = write_text(
      dir / "outside.vti",
      vtk_file("ImageData", "<ImageData WholeExtent=\"0 1 0 1 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n" +
                                image_piece("0 1 0 1 0 1", "0 1 2 3 4 5 6 7", "0") + "</ImageData>\n"));
  what = expect_error(outside);
  EXPECT_NE(what.find("outside the WholeExtent"), std::string::npos) << what;
  const std::string bad = write_text(dir / "bad.vti", vtk_file("ImageData", "<ImageData WholeExtent=\"0 1 0\">\n</ImageData>\n"));
  EXPECT_NE(expect_error(bad).find("WholeExtent"), std::string::npos);
  // An extent alone cannot ask for more points than the file could describe.
  const std::string huge = write_text(
      dir / "huge.vti", vtk_file("ImageData", "<ImageData WholeExtent=\"0 99999 0 99999 0 0\">\n"
                                              "<Piece Extent=\"0 99999 0 99999 0 0\"></Piece>\n</ImageData>\n"));
  what = expect_error(huge);
  EXPECT_NE(what.find("more than the file"), std::string::npos) << what;
  // Truncated in the middle of the XML.
  const std::string cut = write_text(dir / "cut.vti", vtk_file("ImageData", "<ImageData WholeExtent=\"0 1 0 1 0 1\">\n<Piece Ext"));
  EXPECT_NE(expect_error(cut).find("cut.vti"), std::string::npos);
}

TEST(StructuredReader, VoxelsAndPixelsInAVtu) {
  const fs::path dir = test_folder();
  // One voxel of the unit cube (raster order) and one pixel of its bottom face.
  const std::string points = "0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1";
  const std::string cells = "<Cells>" + ascii_array("connectivity", "0 1 2 3 4 5 6 7 0 1 2 3", 1, "Int32") +
                            ascii_array("offsets", "8 12", 1, "Int32") + ascii_array("types", "11 8", 1, "UInt8") +
                            "</Cells>\n";
  const std::string path = write_text(
      dir / "raster.vtu",
      vtk_file("UnstructuredGrid", "<UnstructuredGrid>\n<Piece NumberOfPoints=\"8\" NumberOfCells=\"2\">\n<Points>" +
                                       ascii_array("Points", points, 3, "Float32") + "</Points>\n" + cells +
                                       "</Piece>\n</UnstructuredGrid>\n"));
  const mesh::Mesh m = read_mesh(path);
  mesh::visit_cells(m, [&](const auto& source) {
    mesh::CellIds ids;
    source.get(0, ids);
    EXPECT_EQ(ids.shape, CellShape::Hexahedron);
    EXPECT_EQ((std::array<std::int64_t, 8>{ids.ids[0], ids.ids[1], ids.ids[2], ids.ids[3], ids.ids[4], ids.ids[5],
                                           ids.ids[6], ids.ids[7]}),
              (std::array<std::int64_t, 8>{0, 1, 3, 2, 4, 5, 7, 6}));
    source.get(1, ids);
    EXPECT_EQ(ids.shape, CellShape::Quad);
    EXPECT_EQ(ids.ids[2], 3);
    EXPECT_EQ(ids.ids[3], 2);
  });
}

}  // namespace vtk_structured_reader_test
}  // namespace strata::io
