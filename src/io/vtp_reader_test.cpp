#include <deque>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/vtp_writer.hpp"
#include "io/vtu_reader.hpp"
#include "io/vtu_test_support.hpp"

namespace strata::io {
namespace vtp_reader_test {

using namespace ::testing;
using io::testing::buffer_of;
using io::testing::cells_of;
using io::testing::values_of;
using mesh::Association;
using mesh::CellShape;
using mesh::Mesh;
using mesh::UnstructuredMesh;

Mesh read_vtp_text(const std::string& text) {
  static std::deque<std::string> kept;  // arrays may view the text
  kept.push_back(text);
  return read_vtp_buffer(buffer_of(kept.back(), "t.vtp"));
}

// A vertex, a line, a triangle and a quad, given in an order the writer must change.
Mesh surface_mesh() {
  std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 2, 2};
  Mesh m(UnstructuredMesh(DataArray::owned(std::move(xyz), 3),
                          DataArray::owned(std::vector<std::uint8_t>{5, 3, 9, 1}),
                          DataArray::owned(std::vector<std::int64_t>{0, 3, 5, 9, 10}),
                          DataArray::owned(std::vector<std::int64_t>{0, 1, 2, 2, 4, 0, 1, 2, 3, 4})));
  m.add_field({"c", Association::Cell, DataArray::owned(std::vector<std::int32_t>{10, 11, 12, 13})});
  m.add_field({"p", Association::Point, DataArray::owned(std::vector<double>{5, 6, 7, 8, 9})});
  return m;
}

// PolyData text with the given sections (each a "<Verts>…</Verts>"-style element).
std::string ascii_vtp(const std::string& counts, const std::string& sections, const std::string& cell_data = "") {
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n<PolyData>\n"
         "<Piece NumberOfPoints=\"6\" " +
         counts +
         ">\n<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
         "0 0 0 1 0 0 1 1 0 0 1 0 2 2 2 3 3 3</DataArray></Points>\n" +
         sections + cell_data + "</Piece>\n</PolyData>\n</VTKFile>\n";
}

std::string section(const std::string& name, const std::string& connectivity, const std::string& offsets) {
  return "<" + name + "><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">" + connectivity +
         "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" + offsets + "</DataArray></" +
         name + ">\n";
}

TEST(VtpReader, ReadsWhatTheWriterWritesInEveryEncoding) {
  using Encoding = VtuWriteOptions::Encoding;
  for (Encoding encoding : {Encoding::Ascii, Encoding::Binary, Encoding::Appended})
    for (bool compress : {false, true}) {
      const Mesh m = read_vtp_text(vtp_to_string(surface_mesh(), {encoding, compress}));
      // VTK's order: vertices, lines, polygons; cell data follows the cells.
      const std::vector<std::pair<int, std::vector<std::int64_t>>> expected = {
          {1, {4}}, {3, {2, 4}}, {5, {0, 1, 2}}, {9, {0, 1, 2, 3}}};
      EXPECT_EQ(cells_of(m), expected);
      EXPECT_EQ(values_of(m.fields().get("c").data), (std::vector<double>{13, 11, 10, 12}));
      EXPECT_EQ(values_of(m.fields().get("p").data), (std::vector<double>{5, 6, 7, 8, 9}));
    }
}

TEST(VtpReader, SplitsPolyVerticesPolylinesPolygonsAndStrips) {
  const std::string file =
      ascii_vtp("NumberOfVerts=\"1\" NumberOfLines=\"1\" NumberOfPolys=\"1\" NumberOfStrips=\"1\"",
                section("Verts", "4 5", "2") + section("Lines", "0 1 2", "3") +
                    section("Polys", "0 1 2 3 4", "5") + section("Strips", "0 1 2 3", "4"),
                "<CellData><DataArray type=\"Float32\" Name=\"id\" format=\"ascii\">1 2 3 4</DataArray></CellData>");
  const Mesh m = read_vtp_text(file);
  const std::vector<std::pair<int, std::vector<std::int64_t>>> expected = {
      {1, {4}},       {1, {5}},       {3, {0, 1}},    {3, {1, 2}},    {5, {0, 1, 2}},
      {5, {0, 2, 3}}, {5, {0, 3, 4}}, {5, {0, 1, 2}}, {5, {2, 1, 3}}};
  EXPECT_EQ(cells_of(m), expected);
  EXPECT_EQ(values_of(m.fields().get("id").data), (std::vector<double>{1, 1, 2, 2, 3, 3, 3, 4, 4}));
}

TEST(VtpReader, PointsOnlyIsAnEmptySurface) {
  const Mesh m = read_vtp_text(ascii_vtp("", ""));
  EXPECT_EQ(m.point_count(), 6u);
  EXPECT_EQ(m.cell_count(), 0u);
}

void expect_error(const std::string& text, const std::string& needle) {
  try {
    read_vtp_text(text);
    ADD_FAILURE() << "no error; expected one containing '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), StartsWith("t.vtp:"));
    EXPECT_TRUE(e.where().has_value()) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(needle));
  }
}

TEST(VtpReader, BadInputNamesTheProblem) {
  expect_error(ascii_vtp("NumberOfPolys=\"1\"", ""), "no <Polys>");
  expect_error(ascii_vtp("NumberOfPolys=\"2\"", section("Polys", "0 1", "3 2")), "must not decrease");
  expect_error(ascii_vtp("NumberOfPolys=\"1\"", section("Polys", "0 1", "2")), "too few for Polys");
  expect_error(ascii_vtp("NumberOfLines=\"1\"", section("Lines", "0 9", "2")), "9");
  expect_error(io::testing::ascii_tet(), "PolyData");
}

}  // namespace vtp_reader_test
}  // namespace strata::io
