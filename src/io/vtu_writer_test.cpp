#include "io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <pugixml.hpp>

#include "io/owned_array.hpp"
#include "io/vtp_writer.hpp"
#include "io/vtu_reader.hpp"
#include "io/vtu_test_support.hpp"
#include "mesh/generate.hpp"

namespace strata::io {
namespace vtu_writer_test {

using namespace testing;
using mesh::Association;
using mesh::CellShape;
using mesh::Field;
using mesh::Mesh;
using mesh::UnstructuredMesh;
using Encoding = VtuWriteOptions::Encoding;

// Fields of several element types and component counts on points, cells and the whole mesh.
void add_test_fields(Mesh& m) {
  const std::size_t np = m.point_count(), nc = m.cell_count();
  std::vector<float> t(np);
  std::vector<double> v(np * 3);
  std::vector<std::int8_t> flag(np);
  for (std::size_t i = 0; i < np; ++i) {
    t[i] = 0.1f * static_cast<float>(i) - 3.0f;
    for (int c = 0; c < 3; ++c) v[3 * i + c] = 1.0 / static_cast<double>(i + c + 1);
    flag[i] = static_cast<std::int8_t>(static_cast<int>(i % 256) - 128);
  }
  std::vector<std::int64_t> id(nc);
  std::vector<std::uint16_t> pair(nc * 2);
  for (std::size_t i = 0; i < nc; ++i) {
    id[i] = static_cast<std::int64_t>(i) * 1000003 - (1ll << 40);
    pair[2 * i] = static_cast<std::uint16_t>(i);
    pair[2 * i + 1] = static_cast<std::uint16_t>(65535 - i);
  }
  m.add_field({"T", Association::Point, DataArray::owned(std::move(t))});
  m.add_field({"velocity", Association::Point, DataArray::owned(std::move(v), 3)});
  m.add_field({"flag", Association::Point, DataArray::owned(std::move(flag))});
  m.add_field({"id", Association::Cell, DataArray::owned(std::move(id))});
  m.add_field({"pair", Association::Cell, DataArray::owned(std::move(pair), 2)});
  m.add_field({"steps", Association::Global, DataArray::owned(std::vector<std::int32_t>{1, 2, 3})});
  m.add_field({"time & \"date\"", Association::Global, DataArray::owned(std::vector<double>{0.125})});
}

Mesh box_mesh(int n = 3) {
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Mixed;
  o.n = n;
  o.jitter = 0.1;
  Mesh m = mesh::generate_box(o);
  add_test_fields(m);
  return m;
}
Mesh uniform_mesh() {
  Mesh m(mesh::UniformGrid({-1, 0, 2}, {0.5, 0.25, 2}, {4, 3, 2}));
  add_test_fields(m);
  return m;
}
Mesh shell_mesh() {
  Mesh m(mesh::ShellGrid(2, 2, 0.5, 1.0));
  add_test_fields(m);
  return m;
}

void expect_same_fields(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.fields().size(), b.fields().size());
  for (const auto& field : a.fields().all()) {
    const Field* other = b.fields().find(field.name, field.association);
    ASSERT_NE(other, nullptr) << field.name;
    EXPECT_EQ(other->data.dtype(), field.data.dtype()) << field.name;
    EXPECT_EQ(other->data.components(), field.data.components()) << field.name;
    EXPECT_EQ(values_of(other->data), values_of(field.data)) << field.name;
  }
}

void expect_same_mesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(points_of(a), points_of(b));
  EXPECT_EQ(cells_of(a), cells_of(b));
  expect_same_fields(a, b);
}

std::string describe(const VtuWriteOptions& o) {
  return fmt::format("encoding {} compress {} header64 {}", static_cast<int>(o.encoding), o.compress, o.header64);
}

std::vector<VtuWriteOptions> all_options() {
  std::vector<VtuWriteOptions> out;
  for (Encoding e : {Encoding::Ascii, Encoding::Binary, Encoding::Appended})
    for (bool compress : {false, true})
      for (bool header64 : {false, true}) out.push_back({e, compress, header64});
  return out;
}

void expect_round_trip(const Mesh& m) {
  for (const auto& options : all_options()) {
    SCOPED_TRACE(describe(options));
    const std::string file = vtu_to_string(m, options);
    expect_same_mesh(m, read_text(file));
  }
}

TEST(VtuWriter, RoundTripsUnstructuredInEveryEncoding) { expect_round_trip(box_mesh()); }
TEST(VtuWriter, RoundTripsUniformGridInEveryEncoding) { expect_round_trip(uniform_mesh()); }
/// A shell as read back: its fields plus the FieldData "ShellGrid" that records its structure.
Mesh shell_as_read() {
  Mesh m = shell_mesh();
  m.add_field({"ShellGrid", Association::Global, DataArray::owned(std::vector<double>{2, 2, 0.5, 1.0})});
  return m;
}

TEST(VtuWriter, RoundTripsShellGridInEveryEncoding) {
  for (const auto& options : all_options()) {
    SCOPED_TRACE(describe(options));
    expect_same_mesh(shell_as_read(), read_text(vtu_to_string(shell_mesh(), options)));
  }
}

TEST(VtuWriter, RoundTripsArraysOfManyCompressedBlocks) {
  const Mesh m = box_mesh(16);  // about 100k cells: several 32 KiB blocks per array
  for (bool header64 : {false, true}) {
    expect_same_mesh(m, read_text(vtu_to_string(m, {Encoding::Appended, true, header64})));
    expect_same_mesh(m, read_text(vtu_to_string(m, {Encoding::Binary, true, header64})));
  }
}

TEST(VtuWriter, KeepsIdAndPointTypes) {
  const Mesh m = box_mesh();
  const auto& original = std::get<UnstructuredMesh>(m.geometry());
  const Mesh back = read_text(vtu_to_string(m));
  const auto& read = std::get<UnstructuredMesh>(back.geometry());
  EXPECT_EQ(read.connectivity().dtype(), original.connectivity().dtype());
  EXPECT_EQ(read.points().dtype(), original.points().dtype());
  EXPECT_EQ(read.single_shape(), original.single_shape());
}

TEST(VtuWriter, HeaderAttributesFollowOptions) {
  const Mesh m = uniform_mesh();
  const std::string plain = vtu_to_string(m, {Encoding::Appended, false, false});
  EXPECT_NE(plain.find("header_type=\"UInt32\""), std::string::npos);
  EXPECT_EQ(plain.find("compressor"), std::string::npos);
  EXPECT_NE(plain.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  const std::string packed = vtu_to_string(m, {Encoding::Binary, true, true});
  EXPECT_NE(packed.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(packed.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_EQ(packed.find("AppendedData"), std::string::npos);
  const std::string text = vtu_to_string(m, {Encoding::Ascii, true, true});
  EXPECT_EQ(text.find("compressor"), std::string::npos);
  EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
}

TEST(VtuWriter, AppendedArraysStartAligned) {
  const std::string file = vtu_to_string(box_mesh(), {Encoding::Appended, false, false});
  const std::size_t data = file.find('_', file.find("<AppendedData")) + 1;
  EXPECT_EQ(data % 8, 0u);
  for (std::size_t at = file.find("offset=\""); at != std::string::npos; at = file.find("offset=\"", at + 1)) {
    const std::size_t offset = std::stoull(file.substr(at + 8));
    EXPECT_EQ((data + offset + 4) % 8, 0u) << offset;  // after the UInt32 header
  }
}

// A solver's node record: coordinates and state interleaved (array-of-structs).
struct SolverNode {
  double x, y, z;
  float pressure;
  double velocity[3];
};

TEST(VtuWriter, ArrayOfStructsAndStructOfArraysWriteIdenticalFiles) {
  const Mesh box = box_mesh();
  const auto& grid = std::get<UnstructuredMesh>(box.geometry());
  ASSERT_FALSE(grid.single_shape());
  const std::size_t n = grid.point_count();
  std::vector<SolverNode> aos(n);
  std::vector<double> xs(n), ys(n), zs(n), vx(n), vy(n), vz(n);
  std::vector<float> pressure(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = grid.points().as_double(i, 0), y = grid.points().as_double(i, 1),
                 z = grid.points().as_double(i, 2);
    aos[i] = {x, y, z, static_cast<float>(x - y * z), {x * 2, y * 3, z * 4}};
    xs[i] = x, ys[i] = y, zs[i] = z;
    pressure[i] = aos[i].pressure;
    vx[i] = x * 2, vy[i] = y * 3, vz[i] = z * 4;
  }
  const auto stride = static_cast<std::ptrdiff_t>(sizeof(SolverNode));
  Mesh from_aos(UnstructuredMesh(DataArray(ArrayView<double>::strided(&aos[0].x, n, 3, stride)), grid.shapes(),
                                 grid.offsets(), grid.connectivity()));
  from_aos.add_field(
      {"pressure", Association::Point, DataArray(ArrayView<float>::strided(&aos[0].pressure, n, 1, stride))});
  from_aos.add_field(
      {"velocity", Association::Point, DataArray(ArrayView<double>::strided(aos[0].velocity, n, 3, stride))});
  Mesh from_soa(UnstructuredMesh(DataArray(ArrayView<double>::soa({xs.data(), ys.data(), zs.data()}, n)), grid.shapes(),
                                 grid.offsets(), grid.connectivity()));
  from_soa.add_field({"pressure", Association::Point, DataArray(ArrayView<float>(pressure.data(), n))});
  from_soa.add_field(
      {"velocity", Association::Point, DataArray(ArrayView<double>::soa({vx.data(), vy.data(), vz.data()}, n))});
  for (const auto& options : all_options()) {
    SCOPED_TRACE(describe(options));
    const std::string a = vtu_to_string(from_aos, options), b = vtu_to_string(from_soa, options);
    EXPECT_TRUE(a == b);
    expect_same_fields(from_aos, read_text(a));
  }
}

TEST(VtuWriter, OctahedraBecomeFourTetrahedra) {
  // An octahedron (0..5) and a tetrahedron sharing its apex.
  std::vector<double> xyz = {1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, -1, 0, 0, 1, 0, 0, 2};
  Mesh m(UnstructuredMesh(DataArray::owned(std::move(xyz), 3), DataArray::owned(std::vector<std::uint8_t>{100, 10}),
                          DataArray::owned(std::vector<std::int32_t>{0, 6, 10}),
                          DataArray::owned(std::vector<std::int32_t>{0, 1, 2, 3, 4, 5, 0, 1, 5, 6})));
  m.add_field({"material", Association::Cell, DataArray::owned(std::vector<float>{7, 9})});
  for (const auto& options : all_options()) {
    SCOPED_TRACE(describe(options));
    const Mesh back = read_text(vtu_to_string(m, options));
    ASSERT_EQ(back.cell_count(), 5u);
    const auto c = cells_of(back);
    for (int k = 0; k < 4; ++k) {
      std::vector<std::int64_t> expected;
      for (auto v : mesh::octahedron_tetrahedra[k]) expected.push_back(v);
      EXPECT_EQ(c[k], (std::pair<int, std::vector<std::int64_t>>{10, expected}));
    }
    EXPECT_EQ(c[4].second, (std::vector<std::int64_t>{0, 1, 5, 6}));
    EXPECT_EQ(values_of(back.fields().get("material").data), (std::vector<double>{7, 7, 7, 7, 9}));
    EXPECT_EQ(std::get<UnstructuredMesh>(back.geometry()).connectivity().dtype(), DType::Int32);
  }
}

TEST(VtuWriter, EmptyMesh) {
  Mesh m(UnstructuredMesh(owned_array(std::vector<float>{}, 3), DataArray::owned(std::vector<std::uint8_t>{}),
                          DataArray::owned(std::vector<std::int64_t>{0}),
                          DataArray::owned(std::vector<std::int64_t>{})));
  for (const auto& options : all_options()) {
    SCOPED_TRACE(describe(options));
    const Mesh back = read_text(vtu_to_string(m, options));
    EXPECT_EQ(back.point_count(), 0u);
    EXPECT_EQ(back.cell_count(), 0u);
  }
}

TEST(VtuWriter, WritesFiles) {
  const std::string path = ::testing::TempDir() + "/strata_vtu_writer_test.vtu";
  write_vtu(shell_mesh(), path, {Encoding::Appended, true, true});
  expect_same_mesh(shell_as_read(), read_vtu(path));
  std::remove(path.c_str());
}

TEST(VtuWriter, UnwritablePathIsAnError) { EXPECT_THROW(write_vtu(uniform_mesh(), "/nonexistent-dir/x.vtu"), Error); }

// ---- PolyData ---------------------------------------------------------------------------

// Polys, lines and vertices interleaved, so that the writer must reorder them.
Mesh surface_mesh() {
  std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 2, 2};
  Mesh m(UnstructuredMesh(DataArray::owned(std::move(xyz), 3),
                          DataArray::owned(std::vector<std::uint8_t>{5, 3, 9, 1, 3}),
                          DataArray::owned(std::vector<std::int64_t>{0, 3, 5, 9, 10, 12}),
                          DataArray::owned(std::vector<std::int64_t>{0, 1, 2, 2, 4, 0, 1, 2, 3, 4, 3, 4})));
  m.add_field({"c", Association::Cell, DataArray::owned(std::vector<std::int32_t>{0, 1, 2, 3, 4})});
  m.add_field({"p", Association::Point, DataArray::owned(std::vector<double>{5, 6, 7, 8, 9})});
  return m;
}

std::string text_of(pugi::xml_node piece, const char* section, const char* name) {
  for (pugi::xml_node a : piece.child(section).children("DataArray"))
    if (std::string_view(a.attribute("Name").value()) == name) {
      std::string s = a.text().get();
      s.erase(0, s.find_first_not_of(" \n"));
      s.erase(s.find_last_not_of(" \n") + 1);
      return s;
    }
  return "<missing>";
}

TEST(VtpWriter, SplitsCellsByDimensionInVtkOrder) {
  std::string file = vtp_to_string(surface_mesh(), {Encoding::Ascii});
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(file.c_str()));
  const pugi::xml_node piece = doc.child("VTKFile").child("PolyData").child("Piece");
  EXPECT_STREQ(piece.attribute("NumberOfVerts").value(), "1");
  EXPECT_STREQ(piece.attribute("NumberOfLines").value(), "2");
  EXPECT_STREQ(piece.attribute("NumberOfPolys").value(), "2");
  EXPECT_EQ(text_of(piece, "Verts", "connectivity"), "4");
  EXPECT_EQ(text_of(piece, "Lines", "connectivity"), "2 4 3 4");
  EXPECT_EQ(text_of(piece, "Lines", "offsets"), "2 4");
  EXPECT_EQ(text_of(piece, "Polys", "connectivity"), "0 1 2 0 1 2\n" + std::string(10, ' ') + "3");
  EXPECT_EQ(text_of(piece, "Polys", "offsets"), "3 7");
  EXPECT_EQ(text_of(piece, "CellData", "c"), "3 1 4 0 2");
  EXPECT_EQ(text_of(piece, "PointData", "p"), "5 6 7 8 9");
}

TEST(VtpWriter, WritesEveryEncoding) {
  for (const auto& options : all_options()) {
    const std::string file = vtp_to_string(surface_mesh(), options);
    EXPECT_NE(file.find("type=\"PolyData\""), std::string::npos);
    EXPECT_NE(file.find("<Strips>"), std::string::npos);
  }
}

TEST(VtpWriter, VolumeCellsAreAnError) {
  try {
    vtp_to_string(box_mesh(), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("write a .vtu instead"), std::string::npos) << e.what();
  }
}

}  // namespace vtu_writer_test
}  // namespace strata::io
