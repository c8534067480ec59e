#include "io/vtu_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/base64.hpp"
#include "io/vtu_test_support.hpp"
#include "io/vtu_writer.hpp"

namespace strata::io {
namespace vtu_reader_test {

using namespace testing;
using mesh::Association;
using mesh::CellShape;
using mesh::UnstructuredMesh;

const UnstructuredMesh& cells(const mesh::Mesh& m) { return std::get<UnstructuredMesh>(m.geometry()); }

// ---- Files as VTK 9.1 writes them (vtkXMLUnstructuredGridWriter, one tetrahedron, point
// field T = 1..4, field data time = 1.5) -------------------------------------------------

const char* kVtkHead = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian" header_type="UInt32"%s>
  <UnstructuredGrid>
    <FieldData>
)";

std::string vtk_inline(const std::string& compressor, const std::string& format, const std::string& time,
                       const std::string& t, const std::string& points, const std::string& connectivity,
                       const std::string& offsets, const std::string& types) {
  std::string head = kVtkHead;
  head.replace(head.find("%s"), 2, compressor);
  auto array = [&](const std::string& type, const std::string& name, const std::string& extra, const std::string& v) {
    return "<DataArray type=\"" + type + "\" Name=\"" + name + "\" " + extra + "format=\"" + format +
           "\">\n          " + v + "\n        </DataArray>\n";
  };
  return head + array("Float64", "time", "NumberOfTuples=\"1\" ", time) +
         "    </FieldData>\n    <Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n      <PointData>\n" +
         array("Float32", "T", "", t) + "      </PointData>\n      <CellData>\n      </CellData>\n      <Points>\n" +
         array("Float32", "Points", "NumberOfComponents=\"3\" ", points) + "      </Points>\n      <Cells>\n" +
         array("Int64", "connectivity", "", connectivity) + array("Int64", "offsets", "", offsets) +
         array("UInt8", "types", "", types) + "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

void expect_vtk_tetra(const mesh::Mesh& m) {
  ASSERT_EQ(m.point_count(), 4u);
  ASSERT_EQ(m.cell_count(), 1u);
  EXPECT_EQ(cells(m).single_shape(), CellShape::Tetra);
  EXPECT_EQ(cells_of(m)[0].second, (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_EQ(points_of(m)[3], (std::array<double, 3>{0, 0, 1}));
  const auto& t = m.fields().get("T");
  EXPECT_EQ(t.association, Association::Point);
  EXPECT_EQ(t.data.dtype(), DType::Float32);
  EXPECT_EQ(values_of(t.data), (std::vector<double>{1, 2, 3, 4}));
  const auto* time = m.fields().find("time", Association::Global);
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(values_of(time->data), (std::vector<double>{1.5}));
}

TEST(VtuReader, ReadsVtkAscii) {
  const std::string file =
      vtk_inline("", "ascii", "1.5", "1 2 3 4", "0 0 0 1 0 0\n          0 1 0 0 0 1", "0 1 2 3", "4", "10");
  expect_vtk_tetra(read_text(file));
}

TEST(VtuReader, IgnoresInformationKeysInsideArrays) {
  std::string file = vtk_inline("", "ascii", "1.5", "1 2 3 4", "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "10");
  const std::string key =
      "<InformationKey name=\"L2_NORM_RANGE\" location=\"vtkDataArray\" length=\"2\"><Value index=\"0\">0</Value>"
      "<Value index=\"1\">1</Value></InformationKey>\n";
  file.insert(file.find("</DataArray>", file.find("Name=\"Points\"")), key);
  expect_vtk_tetra(read_text(file));
}

TEST(VtuReader, ReadsVtkBinary) {
  const std::string file = vtk_inline(
      "", "binary", "CAAAAAAAAAAAAPg/",
      "EAAAAAAAgD8AAABAAABAQAAAgEA=", "MAAAAAAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAACAPw==",
      "IAAAAAAAAAAAAAAAAQAAAAAAAAACAAAAAAAAAAMAAAAAAAAA", "CAAAAAQAAAAAAAAA", "AQAAAAo=");
  expect_vtk_tetra(read_text(file));
}

TEST(VtuReader, ReadsVtkBinaryCompressed) {
  const std::string file = vtk_inline(
      " compressor=\"vtkZLibDataCompressor\"", "binary",
      "AQAAAACAAAAIAAAADQAAAA==eF5jYACBH/YAAjcBOA==", "AQAAAACAAAAQAAAAFQAAAA==eF5jYGiwZ2BgcAAiIG5wAAAQgwJA",
      "AQAAAACAAAAwAAAAEQAAAA==eF5jYEAGDfYoXCx8ACe9Aj4=", "AQAAAACAAAAgAAAAEwAAAA==eF5jYIAARijNBKWZoTQAAHAABw==",
      "AQAAAACAAAAIAAAACwAAAA==eF5jYYAAAAAoAAU=", "AQAAAACAAAABAAAACQAAAA==eF7jAgAACwAL");
  expect_vtk_tetra(read_text(file));
}

TEST(VtuReader, ReadsVtkAppendedBase64) {
  const std::string file = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian" header_type="UInt32">
  <UnstructuredGrid>
    <FieldData>
      <DataArray type="Float64" Name="time" NumberOfTuples="1" format="appended" RangeMin="1.5"                  RangeMax="1.5"                  offset="0"                   >
      </DataArray>
    </FieldData>
    <Piece NumberOfPoints="4"                    NumberOfCells="1"                   >
      <PointData>
        <DataArray type="Float32" Name="T" format="appended" RangeMin="1"                    RangeMax="4"                    offset="16"                  >
        </DataArray>
      </PointData>
      <CellData>
      </CellData>
      <Points>
        <DataArray type="Float32" Name="Points" NumberOfComponents="3" format="appended" RangeMin="0"                    RangeMax="1"                    offset="44"                  >
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="appended" RangeMin=""                     RangeMax=""                     offset="116"                 />
        <DataArray type="Int64" Name="offsets" format="appended" RangeMin=""                     RangeMax=""                     offset="164"                 />
        <DataArray type="UInt8" Name="types" format="appended" RangeMin=""                     RangeMax=""                     offset="180"                 >
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
  <AppendedData encoding="base64">
   _CAAAAAAAAAAAAPg/EAAAAAAAgD8AAABAAABAQAAAgEA=MAAAAAAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAACAPw==IAAAAAAAAAAAAAAAAQAAAAAAAAACAAAAAAAAAAMAAAAAAAAACAAAAAQAAAAAAAAAAQAAAAo=
  </AppendedData>
</VTKFile>
)";
  expect_vtk_tetra(read_text(file));
}

// VTK 9.1 with SetByteOrderToBigEndian, SetHeaderTypeToUInt64 and zlib: a tetrahedron and a
// triangle, a 2-component Int32 point field and a Float64 cell field.
TEST(VtuReader, ReadsVtkBigEndianUInt64Compressed) {
  const std::string file = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="BigEndian" header_type="UInt64" compressor="vtkZLibDataCompressor">
  <UnstructuredGrid>
    <Piece NumberOfPoints="5" NumberOfCells="2">
      <PointData>
        <DataArray type="Int32" Name="id" NumberOfComponents="2" format="binary">
          AAAAAAAAAAEAAAAAAACAAAAAAAAAAAAoAAAAAAAAAB8=eF5jYIADxv9AAKSZgNQ/IM0MpP8CaRYg/QcA55wP9Q==
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Float64" Name="q" format="binary">
          AAAAAAAAAAEAAAAAAACAAAAAAAAAAAAQAAAAAAAAABU=eF6zv8AABv/Mn9h0MJTOAQAjywT+
        </DataArray>
      </CellData>
      <Points>
        <DataArray type="Float32" Name="Points" NumberOfComponents="3" format="binary">
          AAAAAAAAAAEAAAAAAACAAAAAAAAAAAA8AAAAAAAAABM=eF5jYEAA+wYGFICNj4wBVsQEew==
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="binary">
          AAAAAAAAAAEAAAAAAACAAAAAAAAAAAA4AAAAAAAAABU=eF5jYEABjFCaCUoz4xBnAQABFQAO
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="binary">
          AAAAAAAAAAEAAAAAAACAAAAAAAAAAAAQAAAAAAAAABA=eF5jYAADFgjFwA4AADsADA==
        </DataArray>
        <DataArray type="UInt8" Name="types" format="binary">
          AAAAAAAAAAEAAAAAAACAAAAAAAAAAAACAAAAAAAAAAo=eF7jYgUAABsAEA==
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";
  const mesh::Mesh m = read_text(file);
  ASSERT_EQ(m.cell_count(), 2u);
  EXPECT_FALSE(cells(m).single_shape());
  const auto c = cells_of(m);
  EXPECT_EQ(c[0], (std::pair<int, std::vector<std::int64_t>>{10, {0, 1, 2, 3}}));
  EXPECT_EQ(c[1], (std::pair<int, std::vector<std::int64_t>>{5, {1, 2, 4}}));
  EXPECT_EQ(points_of(m)[4], (std::array<double, 3>{1, 1, 1}));
  EXPECT_EQ(values_of(m.fields().get("id").data), (std::vector<double>{0, 0, 1, -1, 2, -2, 3, -3, 4, -4}));
  EXPECT_EQ(values_of(m.fields().get("q").data), (std::vector<double>{0.25, -1e300}));
}

// ---- Hand-made appended files ---------------------------------------------------------

TEST(VtuReader, AppendedRawIsZeroCopyWhenAligned) {
  const std::string file = vtu_to_string(read_text(ascii_tet()));
  const mesh::Mesh m = read_vtu_buffer(buffer_of(file));
  const auto* begin = reinterpret_cast<const std::byte*>(file.data());
  auto inside = [&](const DataArray& a) {
    return a.layout().base[0] >= begin && a.layout().base[0] < begin + file.size();
  };
  EXPECT_TRUE(inside(cells(m).points()));
  EXPECT_TRUE(inside(cells(m).connectivity()));
}

TEST(VtuReader, ReadsBigEndianRawWithUInt64Headers) {
  const bool h64 = true, be = true;
  const std::vector<RawArray> arrays = {
      {"Points", "Points", "Float64", payload(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, h64, be), 3},
      {"Cells", "connectivity", "Int32", payload(std::vector<std::int32_t>{0, 1, 2, 3}, h64, be)},
      {"Cells", "offsets", "Int32", payload(std::vector<std::int32_t>{4}, h64, be)},
      {"Cells", "types", "UInt8", payload(std::vector<std::uint8_t>{10}, h64, be)},
      {"PointData", "u16", "UInt16", payload(std::vector<std::uint16_t>{1, 2, 300, 65535}, h64, be)}};
  const mesh::Mesh m = read_text(appended_vtu(arrays, kTetCounts, "byte_order=\"BigEndian\" header_type=\"UInt64\""));
  EXPECT_EQ(cells(m).connectivity().dtype(), DType::Int32);
  EXPECT_EQ(cells(m).points().dtype(), DType::Float64);
  EXPECT_EQ(points_of(m)[1], (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(cells_of(m)[0].second, (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_EQ(values_of(m.fields().get("u16").data), (std::vector<double>{1, 2, 300, 65535}));
}

TEST(VtuReader, ReadsAppendedBase64WithSeparateHeaderRuns) {
  // Uncompressed base64 written with header and data as two padded runs still decodes.
  std::vector<RawArray> arrays = tet_arrays();
  std::string base64;
  std::vector<std::size_t> offsets;
  for (const auto& a : arrays) {
    offsets.push_back(base64.size());
    base64_append(std::span(a.payload).first(4), base64);
    base64_append(std::span(a.payload).subspan(4), base64);
  }
  std::string file = appended_vtu({}, kTetCounts);
  std::string cells_xml = "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" +
                          std::to_string(offsets[0]) + "\"/></Points><Cells>";
  const char* names[] = {"connectivity", "offsets", "types"};
  const char* types[] = {"Int64", "Int64", "UInt8"};
  for (int k = 0; k < 3; ++k)
    cells_xml += std::string("<DataArray type=\"") + types[k] + "\" Name=\"" + names[k] +
                 "\" format=\"appended\" offset=\"" + std::to_string(offsets[k + 1]) + "\"/>";
  file.replace(file.find("<Points>"), file.find("</Cells>") - file.find("<Points>"), cells_xml);
  file.replace(file.find("encoding=\"raw\">\n_"), 17, "encoding=\"base64\">\n_" + base64);
  const mesh::Mesh m = read_text(file);
  EXPECT_EQ(cells_of(m)[0].second, (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_EQ(points_of(m)[2], (std::array<double, 3>{0, 1, 0}));
}

TEST(VtuReader, ReadsEveryNumericTypeAsFields) {
  std::vector<RawArray> arrays = tet_arrays();
  arrays.push_back({"PointData", "i8", "Int8", payload(std::vector<std::int8_t>{-128, -1, 0, 127})});
  arrays.push_back({"PointData", "u8", "UInt8", payload(std::vector<std::uint8_t>{0, 1, 2, 255})});
  arrays.push_back({"PointData", "i16", "Int16", payload(std::vector<std::int16_t>{-32768, 0, 1, 32767})});
  arrays.push_back({"PointData", "u16", "UInt16", payload(std::vector<std::uint16_t>{0, 1, 2, 65535})});
  arrays.push_back({"PointData", "i32", "Int32", payload(std::vector<std::int32_t>{-5, 0, 1, 2147483647})});
  arrays.push_back({"PointData", "u32", "UInt32", payload(std::vector<std::uint32_t>{0, 1, 2, 4294967295u})});
  arrays.push_back({"PointData", "i64", "Int64", payload(std::vector<std::int64_t>{-(1ll << 40), 0, 1, 2})});
  arrays.push_back({"PointData", "u64", "UInt64", payload(std::vector<std::uint64_t>{0, 1, 2, 1ull << 50})});
  arrays.push_back({"PointData", "f32", "Float32", payload(std::vector<float>{0.5f, -1, 2, 3})});
  arrays.push_back({"CellData", "f64x9", "Float64", payload(std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}), 9});
  arrays.push_back(
      {"FieldData", "steps", "Int32", payload(std::vector<std::int32_t>{7, 8, 9}), 1, "NumberOfTuples=\"3\""});
  const mesh::Mesh m = read_text(appended_vtu(arrays, kTetCounts));
  const std::pair<const char*, DType> expected[] = {
      {"i8", DType::Int8},     {"u8", DType::UInt8},     {"i16", DType::Int16}, {"u16", DType::UInt16},
      {"i32", DType::Int32},   {"u32", DType::UInt32},   {"i64", DType::Int64}, {"u64", DType::UInt64},
      {"f32", DType::Float32}, {"f64x9", DType::Float64}};
  for (const auto& [name, type] : expected) EXPECT_EQ(m.fields().get(name).data.dtype(), type) << name;
  EXPECT_EQ(values_of(m.fields().get("i8").data), (std::vector<double>{-128, -1, 0, 127}));
  EXPECT_EQ(values_of(m.fields().get("u32").data), (std::vector<double>{0, 1, 2, 4294967295.0}));
  EXPECT_EQ(m.fields().get("i64").data.as_int64(0), -(1ll << 40));
  EXPECT_EQ(m.fields().get("f64x9").data.components(), 9);
  EXPECT_EQ(m.fields().get("f64x9").association, Association::Cell);
  const auto* steps = m.fields().find("steps", Association::Global);
  ASSERT_NE(steps, nullptr);
  EXPECT_EQ(values_of(steps->data), (std::vector<double>{7, 8, 9}));
}

TEST(VtuReader, ReadsEveryNumericTypeAsAscii) {
  std::string file = ascii_tet();
  const std::string fields =
      "<PointData>\n"
      "<DataArray type=\"Int8\" Name=\"a\" format=\"ascii\">-128 -1 0 127</DataArray>\n"
      "<DataArray type=\"UInt64\" Name=\"b\" format=\"ascii\">0 1 2 18446744073709551615</DataArray>\n"
      "<DataArray type=\"Float32\" Name=\"c\" format=\"ascii\">1e-45 -0 +2.5 3.4028235e38</DataArray>\n"
      "<DataArray type=\"Float64\" Name=\"d\" format=\"ascii\">nan inf -inf 0.1</DataArray>\n"
      "</PointData>\n";
  file.insert(file.find("<Points>"), fields);
  const mesh::Mesh m = read_text(file);
  EXPECT_EQ(values_of(m.fields().get("a").data), (std::vector<double>{-128, -1, 0, 127}));
  EXPECT_EQ(m.fields().get("b").data.view<std::uint64_t>()(3), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(m.fields().get("c").data.view<float>()(0), std::numeric_limits<float>::denorm_min());
  EXPECT_EQ(m.fields().get("c").data.view<float>()(2), 2.5f);
  const auto d = m.fields().get("d").data.view<double>();
  EXPECT_TRUE(std::isnan(d(0)));
  EXPECT_EQ(d(1), std::numeric_limits<double>::infinity());
  EXPECT_EQ(d(3), 0.1);
}

TEST(VtuReader, SetsAsideTextAndArraysWiderThanAField) {
  // As an Exodus run converted by ParaView has them: QA records of 33 characters a tuple,
  // a String array, and a point array of 12 components.
  std::string file = ascii_tet();
  std::string qa;
  for (int i = 0; i < 33; ++i) qa += " 65";
  file.insert(file.find("<Piece"),
              "<FieldData><DataArray type=\"String\" Name=\"note\" NumberOfTuples=\"1\" format=\"ascii\">104 105 0"
              "</DataArray><DataArray type=\"Int8\" Name=\"QA_Records\" NumberOfComponents=\"33\" "
              "NumberOfTuples=\"1\" format=\"ascii\">" +
                  qa + "</DataArray></FieldData>\n");
  std::string wide;
  for (int i = 0; i < 4 * 12; ++i) wide += " 1";
  file.insert(file.find("<Points>"),
              "<PointData><DataArray type=\"Float32\" Name=\"stress\" NumberOfComponents=\"12\" format=\"ascii\">" +
                  wide + "</DataArray></PointData>\n");
  const mesh::Mesh m = read_text(file);
  EXPECT_TRUE(m.fields().empty());
  const auto& aside = m.fields().set_aside();
  ASSERT_EQ(aside.size(), 3u);
  EXPECT_EQ(aside[0].name, "stress");
  EXPECT_EQ(aside[0].association, Association::Point);
  EXPECT_EQ(aside[0].components, 12u);
  EXPECT_EQ(aside[1].name, "note");
  EXPECT_EQ(aside[1].reason, "text");
  EXPECT_EQ(aside[2].name, "QA_Records");
  EXPECT_EQ(aside[2].type, "Int8");
  EXPECT_EQ(aside[2].reason, "33 components (strata holds 1 to 9)");
  // Asked for by name, it says why it is not a field.
  try {
    m.fields().get("QA_Records");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'QA_Records' is a global Int8 array of 33 components, which strata read past"));
  }
  EXPECT_THAT(m.fields().describe(), ::testing::HasSubstr("read past: stress (point Float32 x 12"));
}

TEST(VtuReader, NarrowsIdsOfAnyTypeToInt32) {
  for (const char* type : {"Int8", "UInt8", "Int16", "UInt16", "UInt32", "Int64", "UInt64"}) {
    std::string file = ascii_tet();
    file.replace(file.find("type=\"Int64\" Name=\"connectivity\""), 12, std::string("type=\"") + type + "\"");
    const mesh::Mesh m = read_text(file);
    EXPECT_EQ(cells(m).connectivity().dtype(), DType::Int32) << type;
    EXPECT_EQ(cells_of(m)[0].second, (std::vector<std::int64_t>{0, 1, 2, 3})) << type;
  }
}

TEST(VtuReader, AnIdBeyond32BitsIsNotWrappedIntoRange) {
  // 2^32 + 1 would become 1 if narrowed blindly; it must stay wide and be rejected.
  std::string file = ascii_tet();
  file.replace(file.find("0 1 2 3"), 7, "0 1 2 4294967297");
  try {
    read_text(file);
    FAIL() << "accepted an id beyond the points";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("4294967297"), std::string::npos) << e.what();
  }
}

TEST(VtuReader, KeepsInt32ConnectivityWithInt64Offsets) {
  std::vector<RawArray> arrays = tet_arrays();
  arrays[1] = {"Cells", "connectivity", "Int32", payload(std::vector<std::int32_t>{0, 1, 2, 3})};
  const mesh::Mesh m = read_text(appended_vtu(arrays, kTetCounts));
  EXPECT_EQ(cells(m).connectivity().dtype(), DType::Int32);
  EXPECT_EQ(cells_of(m)[0].second, (std::vector<std::int64_t>{0, 1, 2, 3}));
}

TEST(VtuReader, IntegerPointsBecomeFloat64) {
  const mesh::Mesh m = read_text(ascii_vtu(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "10", "Int32"));
  EXPECT_EQ(cells(m).points().dtype(), DType::Float64);
  EXPECT_EQ(points_of(m)[1], (std::array<double, 3>{1, 0, 0}));
}

TEST(VtuReader, MixedShapesKeepOffsets) {
  const mesh::Mesh m =
      read_text(ascii_vtu(5, 3, "0 0 0 1 0 0 0 1 0 0 0 1 1 1 1", "0 1 2 3 1 2 4 0 4", "4 7 9", "10 5 3"));
  EXPECT_FALSE(cells(m).single_shape());
  const auto c = cells_of(m);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1], (std::pair<int, std::vector<std::int64_t>>{5, {1, 2, 4}}));
  EXPECT_EQ(c[2], (std::pair<int, std::vector<std::int64_t>>{3, {0, 4}}));
}

TEST(VtuReader, MergesPiecesOffsettingPointIds) {
  // Three pieces: a tetrahedron, an empty piece, and a triangle plus a line; point and cell
  // fields present in every non-empty piece.
  auto piece = [](int points, int cells, const std::string& xyz, const std::string& conn, const std::string& offsets,
                  const std::string& types, const std::string& p, const std::string& c) {
    return "<Piece NumberOfPoints=\"" + std::to_string(points) + "\" NumberOfCells=\"" + std::to_string(cells) +
           "\">\n<PointData><DataArray type=\"Float32\" Name=\"p\" format=\"ascii\">" + p +
           "</DataArray></PointData>\n<CellData><DataArray type=\"Int32\" Name=\"c\" format=\"ascii\">" + c +
           "</DataArray></CellData>\n<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">" +
           xyz + "</DataArray></Points>\n<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">" +
           conn + "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" + offsets +
           "</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
           "</DataArray></Cells>\n</Piece>\n";
  };
  const std::string file = "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\"><UnstructuredGrid>\n" +
                           piece(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "10", "1 2 3 4", "7") +
                           "<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\"></Piece>\n" +
                           piece(3, 2, "5 5 5 6 5 5 5 6 5", "0 1 2 2 0", "3 5", "5 3", "5 6 7", "8 9") +
                           "</UnstructuredGrid></VTKFile>\n";
  const mesh::Mesh m = read_text(file);
  ASSERT_EQ(m.point_count(), 7u);
  ASSERT_EQ(m.cell_count(), 3u);
  const auto c = cells_of(m);
  EXPECT_EQ(c[0].second, (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_EQ(c[1], (std::pair<int, std::vector<std::int64_t>>{5, {4, 5, 6}}));
  EXPECT_EQ(c[2], (std::pair<int, std::vector<std::int64_t>>{3, {6, 4}}));
  EXPECT_EQ(points_of(m)[5], (std::array<double, 3>{6, 5, 5}));
  EXPECT_EQ(values_of(m.fields().get("p").data), (std::vector<double>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(values_of(m.fields().get("c").data), (std::vector<double>{7, 8, 9}));
}

TEST(VtuReader, PiecesWithDifferentFieldsAreAnError) {
  const std::string tet = ascii_tet();
  const std::string piece = tet.substr(tet.find("<Piece"), tet.find("</UnstructuredGrid>") - tet.find("<Piece"));
  std::string second = piece;
  second.insert(
      second.find("<Points>"),
      "<PointData><DataArray type=\"Float32\" Name=\"extra\" format=\"ascii\">1 2 3 4</DataArray></PointData>");
  std::string file = tet;
  file.insert(file.find("</UnstructuredGrid>"), second);
  expect_read_error(file, "point and cell fields");
}

TEST(VtuReader, ReadsFileWithOnlyAnEmptyPiece) {
  const mesh::Mesh m = read_text(
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"0\" NumberOfCells=\"0\">"
      "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\"></DataArray></Points>"
      "</Piece></UnstructuredGrid></VTKFile>");
  EXPECT_EQ(m.point_count(), 0u);
  EXPECT_EQ(m.cell_count(), 0u);
}

TEST(VtuReader, ReadsFromDisk) {
  const std::string path = ::testing::TempDir() + "/strata_vtu_reader_test.vtu";
  write_vtu(read_text(ascii_tet()), path);
  const mesh::Mesh m = read_vtu(path);
  EXPECT_EQ(cells_of(m)[0].second, (std::vector<std::int64_t>{0, 1, 2, 3}));
  std::remove(path.c_str());
}

}  // namespace vtu_reader_test
}  // namespace strata::io
