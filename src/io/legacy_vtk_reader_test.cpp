#include "io/legacy_vtk_reader.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace strata::io {
namespace legacy_vtk_reader_test {

using mesh::Association;
using mesh::CellShape;

// A file's bytes built piece by piece: text, and values in big-endian binary.
class Blob {
 public:
  Blob& text(std::string_view s) {
    bytes_ += s;
    return *this;
  }
  template <class T>
  Blob& be(std::initializer_list<T> values) {
    for (T v : values) {
      char b[sizeof(T)];
      std::memcpy(b, &v, sizeof(T));
      if constexpr (std::endian::native == std::endian::little)
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
      bytes_.append(b, sizeof(T));
    }
    return *this;
  }
  const std::string& str() const { return bytes_; }

 private:
  std::string bytes_;
};

mesh::Mesh parse(const std::string& content, const std::string& name = "test.vtk") {
  auto buffer = FileBuffer::external(std::as_bytes(std::span(content.data(), content.size())), name);
  return read_legacy_vtk_buffer(buffer);
}

const mesh::UnstructuredMesh& grid(const mesh::Mesh& m) { return std::get<mesh::UnstructuredMesh>(m.geometry()); }

// Runs the reader and returns its error; fails the test when it does not throw.
Error error_of(const std::string& content) {
  try {
    parse(content);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << content.substr(0, 200);
  return Error("none");
}

// The error names test.vtk and `line`, and its message contains `words`.
void expect_line_error(const std::string& content, std::uint64_t line, std::string_view words) {
  const Error e = error_of(content);
  ASSERT_TRUE(e.where().has_value()) << e.what();
  EXPECT_EQ(e.where()->file, "test.vtk");
  EXPECT_EQ(e.where()->line, line) << e.what();
  EXPECT_NE(std::string(e.what()).find(fmt::format("test.vtk:{}:", line)), std::string::npos) << e.what();
  EXPECT_NE(e.message().find(words), std::string::npos) << e.what();
}

// The error names test.vtk and a byte offset (at `byte` when given).
void expect_byte_error(const std::string& content, std::string_view words, std::optional<std::uint64_t> byte = {}) {
  const Error e = error_of(content);
  ASSERT_TRUE(e.where().has_value()) << e.what();
  EXPECT_EQ(e.where()->file, "test.vtk");
  ASSERT_TRUE(e.where()->byte.has_value()) << e.what();
  if (byte) {
    EXPECT_EQ(*e.where()->byte, *byte) << e.what();
  }
  EXPECT_NE(std::string(e.what()).find("test.vtk"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos);
  EXPECT_NE(e.message().find(words), std::string::npos) << e.what();
}

const std::string kHeader = "# vtk DataFile Version 4.2\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n";
const std::string kBinaryHeader = "# vtk DataFile Version 5.1\ntitle\nBINARY\nDATASET UNSTRUCTURED_GRID\n";

// A tetrahedron, a triangle and a quad on 6 points, classic CELLS layout.
const std::string kMixedPoints =
    "POINTS 6 float\n"
    "0 0 0  1 0 0  0 1 0\n"
    "0 0 1  1 1 0  0 1 1\n";
const std::string kMixedCells =
    "CELLS 3 14\n"
    "4 0 1 2 3\n"
    "3 1 4 2\n"
    "4 0 1 4 2\n"
    "CELL_TYPES 3\n10\n5\n9\n";

std::vector<std::int64_t> ids(const DataArray& a) { return a.to_vector<std::int64_t>(); }

// --- geometry -------------------------------------------------------------------------

TEST(LegacyVtkReader, ClassicCellsOfMixedShapes) {
  const mesh::Mesh m = parse(kHeader + kMixedPoints + kMixedCells);
  const auto& g = grid(m);
  EXPECT_EQ(g.point_count(), 6u);
  ASSERT_EQ(g.cell_count(), 3u);
  EXPECT_FALSE(g.single_shape());
  EXPECT_EQ(g.points().dtype(), DType::Float32);
  EXPECT_EQ(g.points().components(), 3);
  EXPECT_EQ(g.shapes().dtype(), DType::UInt8);
  EXPECT_EQ(g.shapes().to_vector<int>(), (std::vector<int>{10, 5, 9}));
  EXPECT_EQ(ids(g.offsets()), (std::vector<std::int64_t>{0, 4, 7, 11}));
  EXPECT_EQ(ids(g.connectivity()), (std::vector<std::int64_t>{0, 1, 2, 3, 1, 4, 2, 0, 1, 4, 2}));
  EXPECT_EQ(g.offsets().dtype(), g.connectivity().dtype());
  EXPECT_EQ(g.connectivity().dtype(), DType::Int32);
  EXPECT_DOUBLE_EQ(g.points().as_double(5, 2), 1.0);
}

TEST(LegacyVtkReader, Vtk51OffsetsAndConnectivity) {
  const mesh::Mesh m = parse(kHeader + kMixedPoints +
                             "CELLS 4 11\n"
                             "OFFSETS vtktypeint64\n0 4 7 11\n"
                             "CONNECTIVITY vtktypeint64\n0 1 2 3 1 4 2 0 1 4 2\n"
                             "CELL_TYPES 3\n10\n5\n9\n");
  const auto& g = grid(m);
  ASSERT_EQ(g.cell_count(), 3u);
  EXPECT_EQ(ids(g.offsets()), (std::vector<std::int64_t>{0, 4, 7, 11}));
  EXPECT_EQ(ids(g.connectivity()), (std::vector<std::int64_t>{0, 1, 2, 3, 1, 4, 2, 0, 1, 4, 2}));
  EXPECT_EQ(g.shapes().to_vector<int>(), (std::vector<int>{10, 5, 9}));
}

TEST(LegacyVtkReader, OneShapeUsesTheSingleShapeLayout) {
  const mesh::Mesh m = parse(kHeader + kMixedPoints + "CELLS 2 8\n3 0 1 2\n3 1 4 2\nCELL_TYPES 2\n5 5\n");
  const auto& g = grid(m);
  ASSERT_TRUE(g.single_shape());
  EXPECT_EQ(*g.single_shape(), CellShape::Triangle);
  EXPECT_EQ(g.cell_count(), 2u);
  EXPECT_EQ(ids(g.connectivity()), (std::vector<std::int64_t>{0, 1, 2, 1, 4, 2}));
}

TEST(LegacyVtkReader, DoublePointsStayDouble) {
  const mesh::Mesh m = parse(kHeader + "POINTS 1 double\n0.1 0.2 0.3\n");
  EXPECT_EQ(grid(m).points().dtype(), DType::Float64);
  EXPECT_EQ(grid(m).points().as_double(0, 0), 0.1);
  EXPECT_EQ(m.cell_count(), 0u);
}

TEST(LegacyVtkReader, IntegerPointsBecomeFloat64) {
  const mesh::Mesh m = parse(kHeader + "POINTS 2 int\n1 2 3 -4 5 6\n");
  EXPECT_EQ(grid(m).points().dtype(), DType::Float64);
  EXPECT_EQ(grid(m).points().to_vector<double>(), (std::vector<double>{1, 2, 3, -4, 5, 6}));
}

TEST(LegacyVtkReader, PixelsAndVoxelsBecomeQuadsAndHexahedra) {
  const mesh::Mesh m = parse(kHeader +
                             "POINTS 8 float\n0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\n"
                             "CELLS 2 14\n4 0 1 2 3\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 2\n8 11\n");
  const auto& g = grid(m);
  EXPECT_EQ(g.shapes().to_vector<int>(), (std::vector<int>{9, 12}));
  EXPECT_EQ(ids(g.connectivity()), (std::vector<std::int64_t>{0, 1, 3, 2, 0, 1, 3, 2, 4, 5, 7, 6}));
}

TEST(LegacyVtkReader, EmptyGrid) {
  const mesh::Mesh m = parse(kHeader + "POINTS 0 float\nCELLS 0 0\nCELL_TYPES 0\n");
  EXPECT_EQ(m.point_count(), 0u);
  EXPECT_EQ(m.cell_count(), 0u);
}

TEST(LegacyVtkReader, KeywordsIgnoreCaseAndLinesMayEndInCrLf) {
  const mesh::Mesh m = parse(
      "# vtk DataFile Version 3.0\r\ntitle\r\nascii\r\ndataset unstructured_grid\r\n"
      "points 3 float\r\n0 0 0 1 0 0 0 1 0\r\ncells 1 4\r\n3 0 1 2\r\ncell_types 1\r\n5\r\n"
      "point_data 3\r\nscalars s float\r\nlookup_table default\r\n1 2 3\r\n");
  EXPECT_EQ(m.cell_count(), 1u);
  EXPECT_EQ(m.fields().get("s").data.to_vector<float>(), (std::vector<float>{1, 2, 3}));
}

TEST(LegacyVtkReader, ReadsFromAPath) {
  const auto path = std::filesystem::temp_directory_path() / "strata_legacy_vtk_reader_test.vtk";
  {
    std::ofstream out(path, std::ios::binary);
    out << kHeader << kMixedPoints << kMixedCells;
  }
  const mesh::Mesh m = read_legacy_vtk(path.string());
  EXPECT_EQ(m.cell_count(), 3u);
  std::filesystem::remove(path);
  try {
    read_legacy_vtk(path.string());
    FAIL() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
}

// --- attributes -----------------------------------------------------------------------

TEST(LegacyVtkReader, ScalarsWithComponentsAndLookupTable) {
  const mesh::Mesh m = parse(kHeader + kMixedPoints + kMixedCells +
                             "CELL_DATA 3\nSCALARS pair int 2\nLOOKUP_TABLE default\n1 -2 3 -4 5 -6\n"
                             "SCALARS one double\nLOOKUP_TABLE my_table\n0.5 1.5 2.5\n");
  const auto& pair = m.fields().get("pair");
  EXPECT_EQ(pair.association, Association::Cell);
  EXPECT_EQ(pair.data.dtype(), DType::Int32);
  EXPECT_EQ(pair.data.components(), 2);
  EXPECT_EQ(pair.data.to_vector<int>(), (std::vector<int>{1, -2, 3, -4, 5, -6}));
  EXPECT_EQ(m.fields().get("one").data.dtype(), DType::Float64);
  EXPECT_EQ(m.fields().get("one").data.to_vector<double>(), (std::vector<double>{0.5, 1.5, 2.5}));
}

TEST(LegacyVtkReader, VectorsNormalsTensorsAndTextureCoordinates) {
  std::string tensors;
  for (int p = 0; p < 6; ++p)
    for (int c = 0; c < 9; ++c) tensors += std::to_string(p * 10 + c) + " ";
  const mesh::Mesh m = parse(kHeader + kMixedPoints + kMixedCells + "POINT_DATA 6\n" +
                             "VECTORS v float\n0 0 1 0 1 0 1 0 0 1 1 1 2 2 2 3 3 3\n" +
                             "NORMALS n double\n0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1\n" + "TENSORS t float\n" + tensors +
                             "\nTEXTURE_COORDINATES uv 2 float\n0 0 1 0 0 1 1 1 0 0 0 0\n" +
                             "GLOBAL_IDS gid vtkIdType\n10 11 12 13 14 15\n");
  const auto& v = m.fields().get("v");
  EXPECT_EQ(v.data.components(), 3);
  EXPECT_EQ(v.data.dtype(), DType::Float32);
  EXPECT_EQ(v.data.as_double(5, 2), 3.0);
  EXPECT_EQ(m.fields().get("n").data.dtype(), DType::Float64);
  const auto& t = m.fields().get("t");
  EXPECT_EQ(t.data.components(), 9);
  EXPECT_EQ(t.data.as_double(4, 8), 48.0);
  EXPECT_EQ(m.fields().get("uv").data.components(), 2);
  EXPECT_EQ(m.fields().get("gid").data.dtype(), DType::Int64);
  EXPECT_EQ(m.fields().get("gid").data.as_int64(5), 15);
}

TEST(LegacyVtkReader, FieldBlocksInSectionsAndForTheDataset) {
  const mesh::Mesh m = parse(kHeader + "FIELD FieldData 3\ntime 1 1 double\n2.5\nNULL_ARRAY\nsteps 3 1 int\n7 8 9\n" +
                             kMixedPoints + kMixedCells +
                             "CELL_DATA 3\nFIELD FieldData 2\nmat 1 3 unsigned_char\n1 2 3\n"
                             "pressure 2 3 float\n1 2 3 4 5 6\n");
  const auto* time = m.fields().find("time", Association::Global);
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(time->data.as_double(0), 2.5);
  const auto* steps = m.fields().find("steps", Association::Global);
  ASSERT_NE(steps, nullptr);
  EXPECT_EQ(steps->data.components(), 3);
  const auto& mat = m.fields().get("mat");
  EXPECT_EQ(mat.association, Association::Cell);
  EXPECT_EQ(mat.data.dtype(), DType::UInt8);
  EXPECT_EQ(mat.data.to_vector<int>(), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(m.fields().get("pressure").data.components(), 2);
}

TEST(LegacyVtkReader, WideGlobalArraysAreKeptFlat) {
  const mesh::Mesh m = parse(kHeader + "FIELD FieldData 1\nwide 12 1 int\n1 2 3 4 5 6 7 8 9 10 11 12\n");
  const auto* wide = m.fields().find("wide", Association::Global);
  ASSERT_NE(wide, nullptr);
  EXPECT_EQ(wide->data.components(), 1);
  EXPECT_EQ(wide->data.size(), 12u);
}

TEST(LegacyVtkReader, EncodedNamesAreDecoded) {
  const mesh::Mesh m = parse(kHeader + kMixedPoints + kMixedCells +
                             "CELL_DATA 3\nSCALARS temp%20erature%25 float\nLOOKUP_TABLE default\n1 2 3\n");
  EXPECT_NE(m.fields().find("temp erature%"), nullptr) << m.fields().describe();
}

// One FIELD array per data type, with the values 0, 1 (and -1 for signed types).
std::string every_type_ascii() {
  return "FIELD FieldData 13\n"
         "b 1 3 bit\n1 0 1\n"
         "uc 1 3 unsigned_char\n0 1 255\n"
         "c 1 3 char\n0 1 -1\n"
         "us 1 3 unsigned_short\n0 1 65535\n"
         "s 1 3 short\n0 1 -1\n"
         "ui 1 3 unsigned_int\n0 1 4294967295\n"
         "i 1 3 int\n0 1 -1\n"
         "ul 1 3 unsigned_long\n0 1 18446744073709551615\n"
         "l 1 3 long\n0 1 -1\n"
         "i64 1 3 vtktypeint64\n0 1 -9223372036854775808\n"
         "u64 1 3 vtktypeuint64\n0 1 18446744073709551615\n"
         "f 1 3 float\n0 1 -1.5\n"
         "d 1 3 double\n0 1 -1e300\n";
}

void expect_every_type(const mesh::Mesh& m) {
  const auto check = [&](const char* name, DType type, double last) {
    const auto& f = m.fields().get(name);
    EXPECT_EQ(f.association, Association::Point) << name;
    EXPECT_EQ(f.data.dtype(), type) << name;
    ASSERT_EQ(f.data.size(), 3u) << name;
    EXPECT_EQ(f.data.as_double(1), 1 - (type == DType::UInt8 && std::string(name) == "b")) << name;
    EXPECT_EQ(f.data.as_double(2), last) << name;
  };
  check("b", DType::UInt8, 1);
  check("uc", DType::UInt8, 255);
  check("c", DType::Int8, -1);
  check("us", DType::UInt16, 65535);
  check("s", DType::Int16, -1);
  check("ui", DType::UInt32, 4294967295.0);
  check("i", DType::Int32, -1);
  check("ul", DType::UInt64, 18446744073709551615.0);
  check("l", DType::Int64, -1);
  check("i64", DType::Int64, -9223372036854775808.0);
  check("u64", DType::UInt64, 18446744073709551615.0);
  check("f", DType::Float32, -1.5);
  check("d", DType::Float64, -1e300);
  EXPECT_EQ(m.fields().get("ul").data.view<std::uint64_t>()(2), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(m.fields().get("i64").data.view<std::int64_t>()(2), std::numeric_limits<std::int64_t>::min());
}

TEST(LegacyVtkReader, EveryDataTypeInAscii) {
  expect_every_type(parse(kHeader + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOINT_DATA 3\n" + every_type_ascii()));
}

TEST(LegacyVtkReader, EveryDataTypeInBinary) {
  Blob b;
  b.text(kBinaryHeader + "POINTS 3 float\n").be<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}).text("\nPOINT_DATA 3\n");
  b.text("FIELD FieldData 13\nb 1 3 bit\n").text(std::string(1, static_cast<char>(0xA0))).text("\n");
  b.text("uc 1 3 unsigned_char\n").be<std::uint8_t>({0, 1, 255}).text("\n");
  b.text("c 1 3 char\n").be<std::int8_t>({0, 1, -1}).text("\n");
  b.text("us 1 3 unsigned_short\n").be<std::uint16_t>({0, 1, 65535}).text("\n");
  b.text("s 1 3 short\n").be<std::int16_t>({0, 1, -1}).text("\n");
  b.text("ui 1 3 unsigned_int\n").be<std::uint32_t>({0, 1, 4294967295u}).text("\n");
  b.text("i 1 3 int\n").be<std::int32_t>({0, 1, -1}).text("\n");
  b.text("ul 1 3 unsigned_long\n").be<std::uint64_t>({0, 1, std::numeric_limits<std::uint64_t>::max()}).text("\n");
  b.text("l 1 3 long\n").be<std::int64_t>({0, 1, -1}).text("\n");
  b.text("i64 1 3 vtktypeint64\n").be<std::int64_t>({0, 1, std::numeric_limits<std::int64_t>::min()}).text("\n");
  b.text("u64 1 3 vtktypeuint64\n").be<std::uint64_t>({0, 1, std::numeric_limits<std::uint64_t>::max()}).text("\n");
  b.text("f 1 3 float\n").be<float>({0, 1, -1.5f}).text("\n");
  b.text("d 1 3 double\n").be<double>({0, 1, -1e300}).text("\n");
  expect_every_type(parse(b.str()));
}

TEST(LegacyVtkReader, BinaryClassicCells) {
  Blob b;
  b.text(kBinaryHeader + "POINTS 6 double\n").be<double>({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1, 1});
  b.text("\nCELLS 3 14\n").be<std::int32_t>({4, 0, 1, 2, 3, 3, 1, 4, 2, 4, 0, 1, 4, 2});
  b.text("\nCELL_TYPES 3\n").be<std::int32_t>({10, 5, 9});
  b.text("\nCELL_DATA 3\nSCALARS id int\nLOOKUP_TABLE default\n").be<std::int32_t>({7, 8, 9}).text("\n");
  const mesh::Mesh m = parse(b.str());
  const auto& g = grid(m);
  EXPECT_EQ(g.points().dtype(), DType::Float64);
  EXPECT_EQ(g.points().as_double(4, 1), 1.0);
  EXPECT_EQ(g.shapes().to_vector<int>(), (std::vector<int>{10, 5, 9}));
  EXPECT_EQ(ids(g.connectivity()), (std::vector<std::int64_t>{0, 1, 2, 3, 1, 4, 2, 0, 1, 4, 2}));
  EXPECT_EQ(m.fields().get("id").data.to_vector<int>(), (std::vector<int>{7, 8, 9}));
}

TEST(LegacyVtkReader, BinaryVtk51CellsWithVectorsAndLeadingNewlineBytes) {
  // Values whose bytes are whitespace (0x0A, 0x20) right after a header line.
  Blob b;
  b.text(kBinaryHeader + "POINTS 4 float\n").be<float>({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  b.text("\nCELLS 2 4\nOFFSETS vtktypeint64\n").be<std::int64_t>({0, 4});
  b.text("\nCONNECTIVITY vtktypeint64\n").be<std::int64_t>({0, 1, 2, 3});
  b.text("\nCELL_TYPES 1\n").be<std::int32_t>({10});
  b.text("\nCELL_DATA 1\nSCALARS s unsigned_char\nLOOKUP_TABLE default\n").be<std::uint8_t>({0x0A}).text("\n");
  b.text("POINT_DATA 4\nVECTORS v short\n").be<std::int16_t>({0x0A20, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}).text("\n");
  const mesh::Mesh m = parse(b.str());
  EXPECT_EQ(*grid(m).single_shape(), CellShape::Tetra);
  EXPECT_EQ(m.fields().get("s").data.as_int64(0), 0x0A);
  EXPECT_EQ(m.fields().get("v").data.dtype(), DType::Int16);
  EXPECT_EQ(m.fields().get("v").data.as_int64(0, 0), 0x0A20);
  EXPECT_EQ(m.fields().get("v").data.as_int64(3, 2), 11);
}

TEST(LegacyVtkReader, MetadataBlocksAreSkipped) {
  const mesh::Mesh m = parse(kHeader + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nMETADATA\nINFORMATION 0\n\n" +
                             "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\nPOINT_DATA 3\nFIELD FieldData 2\n" +
                             "v 3 3 float\n0 0 0 1 1 1 2 2 2\n"
                             "METADATA\nCOMPONENT_NAMES\nex\n\nzed\nINFORMATION 2\n"
                             "NAME UNITS_LABEL LOCATION vtkDataArray\nDATA m/s\n\n"
                             "NAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2 0 3.4\n\n" +
                             "w 1 3 int\n4 5 6\n");
  EXPECT_EQ(m.fields().get("v").data.components(), 3);
  EXPECT_EQ(m.fields().get("w").data.to_vector<int>(), (std::vector<int>{4, 5, 6}));
}

TEST(LegacyVtkReader, BinaryMetadataAndStringArraysAreSkipped) {
  Blob b;
  b.text(kBinaryHeader + "POINTS 3 float\n").be<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  b.text("\nMETADATA\nINFORMATION 0\n\nCELLS 2 3\nOFFSETS vtktypeint64\n").be<std::int64_t>({0, 3});
  b.text("\nCONNECTIVITY vtktypeint64\n").be<std::int64_t>({0, 1, 2}).text("\nCELL_TYPES 1\n");
  b.be<std::int32_t>({5}).text("\nPOINT_DATA 3\nFIELD FieldData 3\nnames 1 3 string\n");
  b.text(
       "\xC3"
       "a b"
       "\xC0"
       "\x80\x46" +
       std::string(70, 'x'))
      .text("\n");
  b.text("v 2 3 double\n").be<double>({1, 2, 3, 4, 5, 6}).text("\nMETADATA\nCOMPONENT_NAMES\nex\nwhy\n\n");
  b.text("w 1 3 int\n").be<std::int32_t>({4, 5, 6}).text("\n");
  const mesh::Mesh m = parse(b.str());
  EXPECT_EQ(m.fields().find("names"), nullptr);
  EXPECT_EQ(m.fields().get("v").data.as_double(2, 1), 6.0);
  EXPECT_EQ(m.fields().get("w").data.to_vector<int>(), (std::vector<int>{4, 5, 6}));
}

TEST(LegacyVtkReader, AsciiStringArraysAreSkipped) {
  const mesh::Mesh m = parse(kHeader + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOINT_DATA 3\nFIELD f 2\n" +
                             "names 1 3 string\na%20b\n\nc\nw 1 3 int\n4 5 6\n");
  EXPECT_EQ(m.fields().find("names"), nullptr);
  EXPECT_EQ(m.fields().get("w").data.to_vector<int>(), (std::vector<int>{4, 5, 6}));
}

TEST(LegacyVtkReader, LookupTablesAndColorScalars) {
  const mesh::Mesh m = parse(kHeader + "POINTS 2 float\n0 0 0 1 0 0\nPOINT_DATA 2\n" +
                             "SCALARS s float\nLOOKUP_TABLE lut\n1 2\nLOOKUP_TABLE lut 2\n0 0 0 1 1 1 1 1\n" +
                             "COLOR_SCALARS rgb 3\n0 0.5 1 1 1 1\n");
  EXPECT_EQ(m.fields().get("s").data.to_vector<float>(), (std::vector<float>{1, 2}));
  EXPECT_EQ(m.fields().get("rgb").data.components(), 3);
  EXPECT_EQ(m.fields().get("rgb").data.as_double(0, 1), 0.5);
}

// --- bad input: every case is one strata::Error naming the file and the place ----------

TEST(LegacyVtkReaderErrors, WrongMagic) { expect_line_error("# vtk DataFile\nt\nASCII\n", 1, "not a legacy VTK file"); }

TEST(LegacyVtkReaderErrors, EmptyFile) { expect_line_error("", 1, "not a legacy VTK file"); }

TEST(LegacyVtkReaderErrors, TruncatedHeader) {
  expect_line_error("# vtk DataFile Version 2.0\ntitle\n", 3, "unexpected end of file");
}

TEST(LegacyVtkReaderErrors, UnknownFileFormat) {
  expect_line_error("# vtk DataFile Version 2.0\ntitle\nTEXT\nDATASET UNSTRUCTURED_GRID\n", 3, "ASCII or BINARY");
}

TEST(LegacyVtkReaderErrors, UnsupportedDatasetType) {
  expect_line_error("# vtk DataFile Version 2.0\ntitle\nASCII\nDATASET FIELD\nDIMENSIONS 2 2 2\n", 4,
                    "DATASET FIELD is not supported");
}

const std::string kDatasetHead = "# vtk DataFile Version 3.0\ntitle\nASCII\nDATASET ";

TEST(LegacyVtkReaderDatasets, StructuredPointsAreAUniformGrid) {
  const mesh::Mesh m = parse(kDatasetHead +
                             "STRUCTURED_POINTS\nDIMENSIONS 3 2 2\nORIGIN 1 2 3\nSPACING 0.5 1 2\n"
                             "CELL_DATA 2\nSCALARS c int 1\nLOOKUP_TABLE default\n5 6\n");
  const auto* g = std::get_if<mesh::UniformGrid>(&m.geometry());
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->origin(), (Vec3d{1, 2, 3}));
  EXPECT_EQ(m.fields().find("c", Association::Cell)->data.as_int64(1), 6);
  // A 2D image: quads over explicit points.
  const mesh::Mesh flat = parse(kDatasetHead + "STRUCTURED_POINTS\nDIMENSIONS 3 2 1\nORIGIN 0 0 0\nSPACING 1 1 1\n");
  EXPECT_EQ(flat.single_shape(), CellShape::Quad);
  EXPECT_EQ(flat.cell_count(), 2u);
  const Error huge = error_of(kDatasetHead + "STRUCTURED_POINTS\nDIMENSIONS 100000 100000 1\n");
  EXPECT_NE(std::string(huge.what()).find("more than the file"), std::string::npos) << huge.what();
}

TEST(LegacyVtkReaderDatasets, StructuredAndRectilinearGrids) {
  const mesh::Mesh s = parse(kDatasetHead + "STRUCTURED_GRID\nDIMENSIONS 2 2 1\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 1 1 0\n"
                                            "POINT_DATA 4\nSCALARS p float\nLOOKUP_TABLE default\n1 2 3 4\n");
  EXPECT_TRUE(std::holds_alternative<mesh::StructuredGrid>(s.geometry()));
  EXPECT_EQ(s.single_shape(), CellShape::Quad);
  const mesh::Mesh r = parse(kDatasetHead +
                             "RECTILINEAR_GRID\nDIMENSIONS 3 2 2\nX_COORDINATES 3 float\n0 1 3\n"
                             "Y_COORDINATES 2 double\n0 1\nZ_COORDINATES 2 int\n0 4\n");
  EXPECT_EQ(r.cell_count(), 2u);
  EXPECT_EQ(r.bounds().hi.z, 4.0);
  expect_line_error(kDatasetHead + "RECTILINEAR_GRID\nDIMENSIONS 3 2 2\nX_COORDINATES 2 float\n0 1\n", 6,
                    "DIMENSIONS gives that axis 3 points");
  expect_line_error(kDatasetHead + "STRUCTURED_GRID\nDIMENSIONS 2 2 2\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 1 1 0\n", 8,
                    "needs 8 POINTS");
}

TEST(LegacyVtkReaderDatasets, PolyDataSplitsStripsAndRepeatsCellData) {
  const mesh::Mesh m = parse(kDatasetHead +
                             "POLYDATA\nPOINTS 5 float\n0 0 0 1 0 0 0 1 0 1 1 0 2 0 0\n"
                             "TRIANGLE_STRIPS 1 5\n4 0 1 2 3\nVERTICES 1 2\n1 4\n"
                             "CELL_DATA 2\nSCALARS c int 1\nLOOKUP_TABLE default\n7 9\n");
  // VTK's order: the vertex (cell 0), then the strip's two triangles (cell 1).
  ASSERT_EQ(m.cell_count(), 3u);
  const auto& c = m.fields().find("c", Association::Cell)->data;
  EXPECT_EQ(c.as_int64(0), 7);
  EXPECT_EQ(c.as_int64(1), 9);
  EXPECT_EQ(c.as_int64(2), 9);
  EXPECT_EQ(m.shape_counts()[static_cast<int>(CellShape::Triangle)], 2u);
  expect_line_error(kDatasetHead + "POLYDATA\nPOLYGONS 1 4\n3 0 1 2\n", 5, "POLYGONS before POINTS");
}

TEST(LegacyVtkReaderErrors, TruncatedPoints) {
  expect_line_error(kHeader + "POINTS 3 float\n0 0 0 1 0 0 0 1\n", 7, "unexpected end of file");
}

TEST(LegacyVtkReaderErrors, TruncatedBinaryPoints) {
  Blob b;
  b.text(kBinaryHeader + "POINTS 2 float\n").be<float>({0, 0, 0, 1, 0});
  expect_byte_error(b.str(), "POINTS", kBinaryHeader.size() + 15);
}

TEST(LegacyVtkReaderErrors, NotANumber) {
  expect_line_error(kHeader + "POINTS 2 float\n0 0 0\n1 zero 0\n", 7, "expected a number");
}

TEST(LegacyVtkReaderErrors, NanCoordinate) {
  expect_line_error(kHeader + "POINTS 2 float\n0 0 0\n1 nan 0\n", 7, "point 1 has a coordinate that is not finite");
}

TEST(LegacyVtkReaderErrors, InfiniteBinaryCoordinate) {
  Blob b;
  b.text(kBinaryHeader + "POINTS 2 double\n").be<double>({0, 0, 0, 1, 0, std::numeric_limits<double>::infinity()});
  expect_byte_error(b.str(), "point 1 has a coordinate that is not finite", kBinaryHeader.size() + 16 + 5 * 8);
}

TEST(LegacyVtkReaderErrors, PointIdOutOfRange) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 1 4\n3 0 1 6\nCELL_TYPES 1\n5\n", 9,
                    "cell 0 refers to point 6, but there are 6 points");
}

TEST(LegacyVtkReaderErrors, NegativePointId) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 1 4\n3 0 -1 2\nCELL_TYPES 1\n5\n", 9, "refers to point -1");
}

TEST(LegacyVtkReaderErrors, PointIdOutOfRangeInConnectivity) {
  expect_line_error(
      kHeader + kMixedPoints + "CELLS 2 3\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1\n7\n", 13,
      "cell 0 refers to point 7");
}

TEST(LegacyVtkReaderErrors, PointIdOutOfRangeInBinary) {
  Blob b;
  b.text(kBinaryHeader + "POINTS 3 float\n").be<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const std::string cells = "\nCELLS 1 4\n";
  b.text(cells).be<std::int32_t>({3, 0, 1, 3});
  expect_byte_error(b.str(), "refers to point 3", kBinaryHeader.size() + 15 + 36 + cells.size() + 12);
}

TEST(LegacyVtkReaderErrors, UnknownCellType) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n7\n", 11,
                    "VTK cell type 7 (polygon), which strata does not support");
}

TEST(LegacyVtkReaderErrors, CellTypeDisagreesWithVertexCount) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n", 11,
                    "cell 0 is a tetra but has 3 point ids");
}

TEST(LegacyVtkReaderErrors, CellTypesCountDisagreesWithCells) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 2\n5 5\n", 10,
                    "CELL_TYPES 2 does not match the 1 cells");
}

TEST(LegacyVtkReaderErrors, CellCountsDoNotAddUp) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 2 8\n3 0 1 2\n4 0 1 2 3\nCELL_TYPES 2\n5 9\n", 10,
                    "more than CELLS 2 8 leaves room for");
}

TEST(LegacyVtkReaderErrors, CellsHoldMoreThanAnnounced) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 2 9\n3 0 1 2\n3 0 1 2\n1\nCELL_TYPES 2\n5 5\n", 11,
                    "more than the 2 cells it announced");
}

TEST(LegacyVtkReaderErrors, OffsetsMustStartAtZero) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 2 3\nOFFSETS vtktypeint64\n1 3\nCONNECTIVITY vtktypeint64\n0 1 2\n",
                    10, "OFFSETS must start at 0");
}

TEST(LegacyVtkReaderErrors, OffsetsMustNotDecrease) {
  expect_line_error(
      kHeader + kMixedPoints + "CELLS 3 3\nOFFSETS vtktypeint64\n0 3\n2\nCONNECTIVITY vtktypeint64\n0 1 2\n", 11,
      "OFFSETS must not decrease");
}

TEST(LegacyVtkReaderErrors, AbsurdPointCount) {
  expect_line_error(kHeader + "POINTS 1000000000000000 float\n0 0 0\n", 5, "claims 1000000000000000 entries");
}

TEST(LegacyVtkReaderErrors, AbsurdCellCount) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 1000000000000000 4000000000000000\n3 0 1 2\n", 8,
                    "claims 4000000000000000 entries");
}

TEST(LegacyVtkReaderErrors, AbsurdBinaryCellCount) {
  Blob b;
  b.text(kBinaryHeader + "POINTS 3 float\n").be<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  b.text("\nCELLS 1000000000000001 1000000000000000\nOFFSETS vtktypeint64\n").be<std::int64_t>({0, 3});
  expect_byte_error(b.str(), "claims 1000000000000001 entries");
}

TEST(LegacyVtkReaderErrors, AbsurdTupleCount) {
  expect_line_error(kHeader + "FIELD FieldData 1\nbig 3 18446744073709551615 float\n1 2 3\n", 6, "more than the");
}

TEST(LegacyVtkReaderErrors, PointDataCountMismatch) {
  expect_line_error(kHeader + kMixedPoints + kMixedCells + "POINT_DATA 5\n", 16,
                    "POINT_DATA 5 does not match the 6 points");
}

TEST(LegacyVtkReaderErrors, CellDataCountMismatch) {
  expect_line_error(kHeader + kMixedPoints + kMixedCells + "CELL_DATA 4\n", 16,
                    "CELL_DATA 4 does not match the 3 cells");
}

TEST(LegacyVtkReaderErrors, FieldArrayTupleCountMismatch) {
  expect_line_error(kHeader + kMixedPoints + kMixedCells + "CELL_DATA 3\nFIELD f 1\na 1 2 int\n1 2\n", 18,
                    "FIELD array a has 2 tuples but its section has 3");
}

TEST(LegacyVtkReaderErrors, UnknownDataType) {
  expect_line_error(kHeader + "POINTS 1 quad_precision\n0 0 0\n", 5, "unknown data type 'quad_precision'");
}

TEST(LegacyVtkReaderErrors, UnknownKeyword) {
  expect_line_error(kHeader + kMixedPoints + "POLYGONS 1 4\n3 0 1 2\n", 8, "unexpected keyword 'POLYGONS'");
}

TEST(LegacyVtkReaderErrors, AttributeOutsideASection) {
  expect_line_error(kHeader + kMixedPoints + "SCALARS s float\nLOOKUP_TABLE default\n", 8,
                    "unexpected keyword 'SCALARS'");
}

TEST(LegacyVtkReaderErrors, ScalarsWithoutLookupTable) {
  expect_line_error(kHeader + "POINTS 2 float\n0 0 0 1 0 0\nPOINT_DATA 2\nSCALARS s float 1\n1 2\n", 9,
                    "must be followed by LOOKUP_TABLE");
}

TEST(LegacyVtkReaderErrors, TooManyComponents) {
  expect_line_error(kHeader + "POINTS 1 float\n0 0 0\nPOINT_DATA 1\nFIELD f 1\na 10 1 float\n1 2 3 4 5 6 7 8 9 10\n", 9,
                    "strata arrays have 1 to 9");
}

TEST(LegacyVtkReaderErrors, CellsBeforePoints) {
  expect_line_error(kHeader + "CELLS 1 4\n3 0 1 2\n", 5, "CELLS before POINTS");
}

TEST(LegacyVtkReaderErrors, CellsWithoutCellTypes) {
  expect_line_error(kHeader + kMixedPoints + "CELLS 1 4\n3 0 1 2\n", 10, "without the CELL_TYPES");
}

TEST(LegacyVtkReaderErrors, ValueOutOfRangeForItsType) {
  expect_line_error(
      kHeader + "POINTS 1 float\n0 0 0\nPOINT_DATA 1\nSCALARS s unsigned_char\nLOOKUP_TABLE default\n256\n", 10,
      "expected a number");
}

TEST(LegacyVtkReaderErrors, TruncatedBinaryCellTypes) {
  Blob b;
  b.text(kBinaryHeader + "POINTS 3 float\n").be<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  b.text("\nCELLS 1 4\n").be<std::int32_t>({3, 0, 1, 2}).text("\nCELL_TYPES 1\n").be<std::int16_t>({5});
  expect_byte_error(b.str(), "CELL_TYPES");
}

TEST(LegacyVtkReaderErrors, TruncatedMetadata) {
  expect_line_error(kHeader + "POINTS 1 float\n0 0 0\nMETADATA\nINFORMATION 2\nNAME a LOCATION b\n", 10,
                    "unexpected end of file in a METADATA");
}

}  // namespace legacy_vtk_reader_test
}  // namespace strata::io
