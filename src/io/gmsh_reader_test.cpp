#include "io/gmsh_reader.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "mesh/cell_geometry.hpp"

namespace strata::io {
namespace gmsh_reader_test {

using mesh::Association;
using mesh::CellShape;

// --- a small MSH 4.1 writer, ASCII or binary, for the tests' own files ----------------

struct Entity {
  int dimension;
  int tag;
  std::vector<int> physical;
};
struct NodeBlock {
  int dimension, tag;
  bool parametric = false;
  std::vector<std::uint64_t> tags;
  std::vector<double> coordinates;  // 3 per node, plus `dimension` parametric ones when parametric
};
struct ElementBlock {
  int dimension, tag, type;
  std::vector<std::vector<std::uint64_t>> elements;  // element tag, then node tags
};
struct MshFile {
  std::vector<Entity> entities;
  std::vector<NodeBlock> nodes;
  std::vector<ElementBlock> elements;
  std::string extra_sections;  // inserted before $Nodes, as written
  bool with_entities = true;
};

class MshWriter {
 public:
  MshWriter(bool binary, bool big_endian = false, int size_bytes = 8)
      : binary_(binary), big_endian_(big_endian), size_bytes_(size_bytes) {}

  std::string write(const MshFile& f) {
    out_ = fmt::format("$MeshFormat\n4.1 {} {}\n", binary_ ? 1 : 0, size_bytes_);
    if (binary_) {
      value<std::int32_t>(1);
      out_ += "\n";
    }
    out_ += "$EndMeshFormat\n$PhysicalNames\n1\n3 7 \"the solid\"\n$EndPhysicalNames\n";
    if (f.with_entities) entities(f);
    out_ += f.extra_sections;
    nodes(f);
    elements(f);
    return out_;
  }

  template <class T>
  void value(T v) {
    if (!binary_) {
      out_ += fmt::format("{} ", v);
      return;
    }
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big_endian_ != (std::endian::native == std::endian::big))
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    out_.append(b, sizeof(T));
  }
  void size(std::uint64_t v) {
    if (size_bytes_ == 4) return value(static_cast<std::uint32_t>(v));
    value(v);
  }
  void newline() {
    if (!binary_) out_ += "\n";
  }
  void begin(std::string_view name) { out_ += fmt::format("${}\n", name); }
  void end(std::string_view name) { out_ += fmt::format("{}$End{}\n", binary_ ? "\n" : "", name); }

 private:
  void entities(const MshFile& f) {
    begin("Entities");
    for (int d = 0; d < 4; ++d)
      size(std::count_if(f.entities.begin(), f.entities.end(), [&](auto& e) { return e.dimension == d; }));
    newline();
    for (int d = 0; d < 4; ++d) {
      for (const Entity& e : f.entities) {
        if (e.dimension != d) continue;
        value<std::int32_t>(e.tag);
        for (int k = 0; k < (d == 0 ? 3 : 6); ++k) value<double>(0.5 * k);
        size(e.physical.size());
        for (int p : e.physical) value<std::int32_t>(p);
        if (d > 0) {
          size(2);
          value<std::int32_t>(1);
          value<std::int32_t>(-2);
        }
        newline();
      }
    }
    end("Entities");
  }

  void nodes(const MshFile& f) {
    begin("Nodes");
    std::uint64_t count = 0, lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
    for (const auto& b : f.nodes)
      for (auto t : b.tags) count++, lo = std::min(lo, t), hi = std::max(hi, t);
    size(f.nodes.size());
    size(count);
    size(count ? lo : 0);
    size(hi);
    newline();
    for (const auto& b : f.nodes) {
      value<std::int32_t>(b.dimension);
      value<std::int32_t>(b.tag);
      value<std::int32_t>(b.parametric);
      size(b.tags.size());
      newline();
      for (auto t : b.tags) {
        size(t);
        newline();
      }
      const std::size_t per_node = 3 + (b.parametric ? b.dimension : 0);
      for (std::size_t i = 0; i < b.coordinates.size(); ++i) {
        value<double>(b.coordinates[i]);
        if ((i + 1) % per_node == 0) newline();
      }
    }
    end("Nodes");
  }

  void elements(const MshFile& f) {
    begin("Elements");
    std::uint64_t count = 0;
    for (const auto& b : f.elements) count += b.elements.size();
    size(f.elements.size());
    size(count);
    size(1);
    size(count);
    newline();
    for (const auto& b : f.elements) {
      value<std::int32_t>(b.dimension);
      value<std::int32_t>(b.tag);
      value<std::int32_t>(b.type);
      size(b.elements.size());
      newline();
      for (const auto& e : b.elements) {
        for (auto v : e) size(v);
        newline();
      }
    }
    end("Elements");
  }

  bool binary_, big_endian_;
  int size_bytes_;
  std::string out_;
};

// One of each 3D element type (Gmsh's vertex order) side by side, plus two boundary
// triangles; node tags are sparse (10, 13, 16, ...), entity 1 (volume) is in physical group
// 7, entity 2 (surface) in 8, and the surface entity 3 in none.
MshFile mixed_file() {
  const std::vector<std::array<double, 3>> tet = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<double, 3>> hex = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<std::array<double, 3>> prism = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  const std::vector<std::array<double, 3>> pyramid = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  MshFile f;
  f.entities = {{0, 1, {}}, {2, 2, {8, 9}}, {2, 3, {}}, {3, 1, {7}}};
  NodeBlock block{3, 1, false, {}, {}};
  ElementBlock volume{3, 1, 0, {}};
  std::uint64_t tag = 10, element = 1;
  double shift = 0;
  auto add = [&](const std::vector<std::array<double, 3>>& points, int type) {
    std::vector<std::uint64_t> e{element++};
    for (const auto& p : points) {
      block.tags.push_back(tag);
      block.coordinates.insert(block.coordinates.end(), {p[0] + shift, p[1], p[2]});
      e.push_back(tag);
      tag += 3;
    }
    shift += 2;
    f.elements.push_back(ElementBlock{3, 1, type, {e}});
  };
  add(tet, 4);
  add(hex, 5);
  add(prism, 6);
  add(pyramid, 7);
  f.nodes.push_back(block);
  // Boundary triangles on the tetrahedron's nodes (tags 10, 13, 16, 19).
  f.elements.push_back(ElementBlock{2, 2, 2, {{element, 10, 16, 13}}});
  f.elements.push_back(ElementBlock{2, 3, 2, {{element + 1, 10, 13, 19}}});
  return f;
}

mesh::Mesh parse(const std::string& content, const std::string& name = "test.msh") {
  auto buffer = FileBuffer::external(std::as_bytes(std::span(content.data(), content.size())), name);
  return read_gmsh_buffer(buffer);
}

const mesh::UnstructuredMesh& grid(const mesh::Mesh& m) { return std::get<mesh::UnstructuredMesh>(m.geometry()); }
std::vector<std::int64_t> ids(const DataArray& a) { return a.to_vector<std::int64_t>(); }

Error error_of(const std::string& content) {
  try {
    parse(content);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << content.substr(0, 300);
  return Error("none");
}

void expect_line_error(const std::string& content, std::uint64_t line, std::string_view words) {
  const Error e = error_of(content);
  ASSERT_TRUE(e.where().has_value()) << e.what();
  EXPECT_EQ(e.where()->file, "test.msh");
  EXPECT_EQ(e.where()->line, line) << e.what();
  EXPECT_NE(std::string(e.what()).find(fmt::format("test.msh:{}:", line)), std::string::npos) << e.what();
  EXPECT_NE(e.message().find(words), std::string::npos) << e.what();
}

void expect_byte_error(const std::string& content, std::string_view words) {
  const Error e = error_of(content);
  ASSERT_TRUE(e.where().has_value()) << e.what();
  EXPECT_EQ(e.where()->file, "test.msh");
  EXPECT_TRUE(e.where()->byte.has_value()) << e.what();
  EXPECT_NE(std::string(e.what()).find("test.msh"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos);
  EXPECT_NE(e.message().find(words), std::string::npos) << e.what();
}

std::string ascii(const MshFile& f) { return MshWriter(false).write(f); }
std::string binary(const MshFile& f) { return MshWriter(true).write(f); }

// Replaces the first occurrence of `from` in `text` (which must have it).
std::string replaced(std::string text, std::string_view from, std::string_view to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// --- what the reader makes of a valid file ---------------------------------------------

void expect_mixed_mesh(const mesh::Mesh& m) {
  const auto& g = grid(m);
  ASSERT_EQ(g.point_count(), 23u);
  ASSERT_EQ(g.cell_count(), 6u);
  EXPECT_EQ(g.points().dtype(), DType::Float64);
  EXPECT_EQ(g.shapes().to_vector<int>(), (std::vector<int>{10, 12, 13, 14, 5, 5}));
  EXPECT_EQ(ids(g.offsets()), (std::vector<std::int64_t>{0, 4, 12, 18, 23, 26, 29}));
  // Tags 10, 13, ... became 0, 1, ... in file order; the prism's triangles were flipped.
  const std::vector<std::int64_t> expected = {0,  1,  2,  3,  4,  5,  6,  7,  8, 9, 10, 11, 12, 14, 13,
                                              15, 17, 16, 18, 19, 20, 21, 22, 0, 2, 1,  0,  1,  3};
  EXPECT_EQ(ids(g.connectivity()), expected);
  EXPECT_EQ(g.connectivity().dtype(), DType::Int32);
  const auto& physical = m.fields().get("gmsh:physical");
  EXPECT_EQ(physical.association, Association::Cell);
  EXPECT_EQ(physical.data.dtype(), DType::Int32);
  EXPECT_EQ(physical.data.to_vector<int>(), (std::vector<int>{7, 7, 7, 7, 8, 0}));
  const auto& geometrical = m.fields().get("gmsh:geometrical");
  EXPECT_EQ(geometrical.data.dtype(), DType::Int32);
  EXPECT_EQ(geometrical.data.to_vector<int>(), (std::vector<int>{1, 1, 1, 1, 2, 3}));
  EXPECT_EQ(g.points().as_double(4, 0), 2.0);  // the hexahedron starts at x = 2
}

TEST(GmshReader, AsciiMixedElements) { expect_mixed_mesh(parse(ascii(mixed_file()))); }

TEST(GmshReader, BinaryLittleEndian) { expect_mixed_mesh(parse(binary(mixed_file()))); }

TEST(GmshReader, BinaryBigEndian) { expect_mixed_mesh(parse(MshWriter(true, true).write(mixed_file()))); }

TEST(GmshReader, BinaryWithFourByteSizes) { expect_mixed_mesh(parse(MshWriter(true, false, 4).write(mixed_file()))); }

TEST(GmshReader, EveryVolumeIsPositiveInVtkOrder) {
  const mesh::Mesh m = parse(ascii(mixed_file()));
  int volumes = 0;
  mesh::visit_cells(m, [&](const auto& cells) {
    mesh::Cell cell;
    for (std::size_t i = 0; i < cells.cell_count(); ++i) {
      mesh::load_cell(cells, i, cell);
      if (mesh::shape_info(cell.shape).dimension < 3) continue;
      EXPECT_GT(mesh::cell_measure(cell.shape, cell.coordinates()), 0) << mesh::shape_info(cell.shape).name;
      ++volumes;
    }
  });
  EXPECT_EQ(volumes, 4);
  // Gmsh's own prism order is a negative VTK wedge: the reason the reader reorders it.
  const std::vector<Vec3d> gmsh_prism = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  EXPECT_LT(mesh::cell_measure(CellShape::Wedge, gmsh_prism), 0);
}

TEST(GmshReader, LowerDimensionalElementsAreKept) {
  MshFile f;
  f.entities = {{0, 1, {3}}, {1, 1, {4}}};
  f.nodes = {{0, 1, false, {1, 2}, {0, 0, 0, 1, 0, 0}}};
  f.elements = {{0, 1, 15, {{1, 1}, {2, 2}}}, {1, 1, 1, {{3, 1, 2}}}};
  const mesh::Mesh m = parse(ascii(f));
  EXPECT_EQ(grid(m).shapes().to_vector<int>(), (std::vector<int>{1, 1, 3}));
  EXPECT_EQ(m.fields().get("gmsh:physical").data.to_vector<int>(), (std::vector<int>{3, 3, 4}));
}

TEST(GmshReader, OneShapeUsesTheSingleShapeLayout) {
  MshFile f;
  f.entities = {{3, 5, {1}}};
  f.nodes = {{3, 5, false, {1, 2, 3, 4, 5}, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}}};
  f.elements = {{3, 5, 4, {{1, 1, 2, 3, 4}, {2, 2, 3, 4, 5}}}};
  const mesh::Mesh m = parse(binary(f));
  ASSERT_TRUE(grid(m).single_shape());
  EXPECT_EQ(*grid(m).single_shape(), CellShape::Tetra);
  EXPECT_EQ(ids(grid(m).connectivity()), (std::vector<std::int64_t>{0, 1, 2, 3, 1, 2, 3, 4}));
}

TEST(GmshReader, SparseNodeTagsMapToFileOrder) {
  MshFile f;
  f.with_entities = false;
  f.nodes = {{2, 1, false, {5, 4000000000000, 17}, {0, 0, 0, 1, 0, 0, 0, 1, 0}}};
  f.elements = {{2, 1, 2, {{9, 17, 5, 4000000000000}}}};
  for (const bool bin : {false, true}) {
    const mesh::Mesh m = parse(MshWriter(bin).write(f));
    EXPECT_EQ(ids(grid(m).connectivity()), (std::vector<std::int64_t>{2, 0, 1}));
    EXPECT_EQ(m.fields().get("gmsh:physical").data.to_vector<int>(), (std::vector<int>{0}));  // no $Entities
    EXPECT_EQ(m.fields().get("gmsh:geometrical").data.to_vector<int>(), (std::vector<int>{1}));
  }
}

TEST(GmshReader, ParametricCoordinatesAreSkipped) {
  MshFile f;
  f.nodes = {{2, 1, true, {1, 2, 3}, {0, 0, 0, 0.1, 0.2, 1, 0, 0, 0.3, 0.4, 0, 1, 0, 0.5, 0.6}}};
  f.elements = {{2, 1, 2, {{1, 1, 2, 3}}}};
  for (const bool bin : {false, true}) {
    const mesh::Mesh m = parse(MshWriter(bin).write(f));
    EXPECT_EQ(grid(m).points().to_vector<double>(), (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  }
}

TEST(GmshReader, UnknownSectionsAreSkipped) {
  MshFile f = mixed_file();
  f.extra_sections =
      "$Comments\nanything $Nodes at all\n$EndComments\n"
      "$Periodic\n1\n1 2 1\n$EndPeriodic\n"
      "$NodeData\n1\n\"temperature\"\n1\n0.0\n3\n0\n1\n1\n10 1.5\n$EndNodeData\n";
  expect_mixed_mesh(parse(ascii(f)));
  f.extra_sections = std::string("$Binary\n") + std::string("\0\n\x01$End", 7) + "\n$EndBinary\n";
  expect_mixed_mesh(parse(binary(f)));
}

TEST(GmshReader, PartitionedEntitiesGiveTheirOwnOrTheirParentsPhysicalTags) {
  // Volume 1 (physical 7) split into partitioned volumes 2 (no tags of its own) and 3
  // (physical 5); a tetrahedron in each.
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Entities\n0 0 0 1\n1 0 0 0 1 1 1 1 7 0\n$EndEntities\n"
      "$PartitionedEntities\n2\n1\n3 2\n0 0 0 2\n"
      "2 3 1 1 1 0 0 0 1 1 1 0 0\n"
      "3 3 1 1 2 0 0 0 1 1 1 1 5 0\n$EndPartitionedEntities\n"
      "$Nodes\n1 4 1 4\n3 2 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n"
      "$Elements\n2 2 1 2\n3 2 4 1\n1 1 2 3 4\n3 3 4 1\n2 1 2 3 4\n$EndElements\n";
  const mesh::Mesh m = parse(text);
  EXPECT_EQ(m.fields().get("gmsh:physical").data.to_vector<int>(), (std::vector<int>{7, 5}));
  EXPECT_EQ(m.fields().get("gmsh:geometrical").data.to_vector<int>(), (std::vector<int>{2, 3}));
}

TEST(GmshReader, ReadsFromAPath) {
  const auto path = std::filesystem::temp_directory_path() / "strata_gmsh_reader_test.msh";
  {
    std::ofstream out(path, std::ios::binary);
    out << binary(mixed_file());
  }
  expect_mixed_mesh(read_gmsh(path.string()));
  std::filesystem::remove(path);
  EXPECT_THROW(read_gmsh(path.string()), Error);
}

// --- MSH 2.2 ---------------------------------------------------------------------------

// A tetrahedron and a prism sharing a face, with a boundary triangle: sparse node tags,
// physical and elementary tags on each element.
const char* const kMsh22 = R"msh($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
1
3 7 "solid"
$EndPhysicalNames
$Nodes
7
10 0 0 0
11 1 0 0
12 0 1 0
13 0 0 1
14 1 0 1
15 0 1 1
20 0 0 2
$EndNodes
$Elements
3
1 6 2 7 3 10 11 12 13 14 15
2 4 2 7 4 13 14 15 20
5 2 2 9 5 10 11 12
$EndElements
)msh";

void put_i32(std::string& out, std::int32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }
void put_f64(std::string& out, double v) { out.append(reinterpret_cast<const char*>(&v), 8); }

// The same mesh as a binary MSH 2.2 file, elements in blocks of one type.
std::string binary_msh22() {
  std::string f = "$MeshFormat\n2.2 1 8\n";
  put_i32(f, 1);
  f += "\n$EndMeshFormat\n$Nodes\n7\n";
  const double xyz[7][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {0, 0, 2}};
  const int tags[7] = {10, 11, 12, 13, 14, 15, 20};
  for (int i = 0; i < 7; ++i) {
    put_i32(f, tags[i]);
    for (double c : xyz[i]) put_f64(f, c);
  }
  f += "\n$EndNodes\n$Elements\n3\n";
  for (const std::vector<int>& block : std::vector<std::vector<int>>{{6, 1, 2, 1, 7, 3, 10, 11, 12, 13, 14, 15},
                                                                    {4, 1, 2, 2, 7, 4, 13, 14, 15, 20},
                                                                    {2, 1, 2, 5, 9, 5, 10, 11, 12}})
    for (int v : block) put_i32(f, v);
  f += "\n$EndElements\n";
  return f;
}

void expect_msh22_mesh(const mesh::Mesh& m) {
  EXPECT_EQ(m.point_count(), 7u);
  ASSERT_EQ(m.cell_count(), 3u);
  EXPECT_EQ(ids(grid(m).shapes()), (std::vector<std::int64_t>{13, 10, 5}));
  // The prism's triangles turned for VTK (0, 2, 1 / 3, 5, 4); node tags renumbered by file order.
  EXPECT_EQ(ids(grid(m).connectivity()), (std::vector<std::int64_t>{0, 2, 1, 3, 5, 4, 3, 4, 5, 6, 0, 1, 2}));
  EXPECT_EQ(ids(m.fields().get("gmsh:physical").data), (std::vector<std::int64_t>{7, 7, 9}));
  EXPECT_EQ(ids(m.fields().get("gmsh:geometrical").data), (std::vector<std::int64_t>{3, 4, 5}));
}

TEST(GmshReader, Msh22Ascii) { expect_msh22_mesh(parse(kMsh22)); }

TEST(GmshReader, Msh22Binary) { expect_msh22_mesh(parse(binary_msh22())); }

TEST(GmshReaderErrors, Msh22ElementOnAMissingNode) {
  std::string f = kMsh22;
  f.replace(f.find("5 2 2 9 5 10 11 12"), 18, "5 2 2 9 5 10 11 99");
  expect_line_error(f, 22, "element 5 refers to node 99, which $Nodes does not define");
}

TEST(GmshReaderErrors, Msh22RepeatedNodeTag) {
  std::string f = kMsh22;
  f.replace(f.find("20 0 0 2"), 8, "10 0 0 2");
  expect_line_error(f, 16, "node tag 10 appears twice");
}

TEST(GmshReaderErrors, Msh22TruncatedBinary) {
  const std::string f = binary_msh22();
  expect_byte_error(f.substr(0, f.find("$Elements") + 40), "$Elements claims 3 entries");
}

TEST(GmshReaderErrors, Msh22BadElementBlock) {
  std::string f = binary_msh22();
  const std::size_t at = f.find("$Elements\n3\n") + 12 + 4;  // the first block's size
  const std::int32_t huge = 1000;
  f.replace(at, 4, std::string(reinterpret_cast<const char*>(&huge), 4));
  expect_byte_error(f, "an element block of 1000 elements");
}

// --- bad input: every case is one strata::Error naming the file and the place ----------

TEST(GmshReaderErrors, WrongMagic) { expect_line_error("$MeshFmt\n4.1 0 8\n", 1, "not a Gmsh MSH file"); }

TEST(GmshReaderErrors, EmptyFile) { expect_line_error("", 1, "not a Gmsh MSH file"); }

TEST(GmshReaderErrors, UnsupportedVersion) {
  expect_line_error("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", 2, "MSH version 3.0 is not supported");
}

TEST(GmshReaderErrors, BadFileType) {
  expect_line_error("$MeshFormat\n4.1 2 8\n$EndMeshFormat\n", 2, "file type must be 0 (ASCII) or 1 (binary)");
}

TEST(GmshReaderErrors, BadDataSize) { expect_line_error("$MeshFormat\n4.1 0 6\n$EndMeshFormat\n", 2, "data size"); }

TEST(GmshReaderErrors, BadByteOrderCheck) {
  expect_byte_error(replaced(binary(mixed_file()), std::string("\x01\0\0\0", 4), std::string("\x02\0\0\0", 4)),
                    "byte order check");
}

TEST(GmshReaderErrors, MissingEndOfSection) {
  const std::string text = replaced(ascii(mixed_file()), "$EndNodes", "$EndNode");
  const Error e = error_of(text);
  EXPECT_NE(e.message().find("expected $EndNodes, found '$EndNode'"), std::string::npos) << e.what();
  EXPECT_TRUE(e.where() && e.where()->line) << e.what();
}

TEST(GmshReaderErrors, UnterminatedUnknownSection) {
  expect_line_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Comments\nno end\n", 4, "has no $EndComments line");
}

TEST(GmshReaderErrors, TruncatedAsciiNodes) {
  const std::string text = ascii(mixed_file());
  const Error e = error_of(text.substr(0, text.find("$EndNodes") - 10));
  EXPECT_TRUE(e.where() && e.where()->line) << e.what();
  EXPECT_NE(std::string(e.what()).find("test.msh:"), std::string::npos);
  EXPECT_NE(e.message().find("unexpected end of file"), std::string::npos) << e.what();
}

TEST(GmshReaderErrors, TruncatedBinaryElements) {
  const std::string text = binary(mixed_file());
  expect_byte_error(text.substr(0, text.find("$EndElements") - 20), "remain");
}

TEST(GmshReaderErrors, NodeCountDisagreesWithBlocks) {
  MshFile f = mixed_file();
  const std::string text = replaced(ascii(f), "$Nodes\n1 23 10 76", "$Nodes\n1 24 10 76");
  expect_line_error(text, 64, "$Nodes announced 24 nodes but its blocks hold 23");
}

TEST(GmshReaderErrors, NodeBlockLargerThanAnnounced) {
  expect_line_error(replaced(ascii(mixed_file()), "$Nodes\n1 23 10 76", "$Nodes\n1 22 10 76"), 17,
                    "node blocks hold more than the 22 nodes");
}

TEST(GmshReaderErrors, NodeTagOutOfRange) {
  expect_line_error(replaced(ascii(mixed_file()), "$Nodes\n1 23 10 76", "$Nodes\n1 23 10 70"), 39,
                    "node tag 73 is outside the range [10, 70]");
}

TEST(GmshReaderErrors, DuplicateNodeTag) {
  expect_line_error(replaced(ascii(mixed_file()), "\n13 \n", "\n10 \n"), 19, "node tag 10 appears twice");
}

TEST(GmshReaderErrors, NanCoordinate) {
  MshFile f = mixed_file();
  f.nodes[0].coordinates[4] = std::numeric_limits<double>::quiet_NaN();
  expect_line_error(ascii(f), 42, "node 1 has a coordinate that is not finite");
  expect_byte_error(binary(f), "node 1 has a coordinate that is not finite");
}

TEST(GmshReaderErrors, ElementRefersToAMissingNode) {
  MshFile f = mixed_file();
  f.elements.back().elements[0][3] = 11;  // between the sparse tags 10 and 13
  expect_line_error(ascii(f), 78, "element 6 refers to node 11, which $Nodes does not define");
  expect_byte_error(binary(f), "element 6 refers to node 11");
}

TEST(GmshReaderErrors, UnsupportedElementType) {
  MshFile f = mixed_file();
  f.elements[0].type = 11;
  expect_line_error(ascii(f), 67, "Gmsh element type 11 (10-node second-order tetrahedron) is not supported");
  expect_byte_error(binary(f), "element type 11");
}

TEST(GmshReaderErrors, ElementCountDisagreesWithBlocks) {
  expect_line_error(replaced(ascii(mixed_file()), "$Elements\n6 6 1 6", "$Elements\n6 7 1 6"), 79,
                    "$Elements announced 7 elements but its blocks hold 6");
}

TEST(GmshReaderErrors, ElementBlockLargerThanAnnounced) {
  expect_line_error(replaced(ascii(mixed_file()), "$Elements\n6 6 1 6", "$Elements\n6 5 1 6"), 77,
                    "exceeds the 0 $Elements announced");
}

TEST(GmshReaderErrors, ElementsBeforeNodes) {
  expect_line_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Elements\n0 0 0 0\n$EndElements\n", 4,
                    "$Elements before $Nodes");
}

TEST(GmshReaderErrors, NoNodes) { expect_line_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 4, "no $Nodes section"); }

TEST(GmshReaderErrors, AbsurdNodeCount) {
  expect_line_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1000000000000000 1 1000000000000000\n", 5,
                    "$Nodes claims 1000000000000000 entries");
}

TEST(GmshReaderErrors, AbsurdBinaryElementCount) {
  std::string text = binary(MshFile{});
  text = text.substr(0, text.find("$Elements")) + "$Elements\n";
  for (std::uint64_t v : {1ull, 1000000000000000ull, 1ull, 1000000000000000ull}) {
    char b[8];
    std::memcpy(b, &v, 8);  // little-endian, as the writer's byte order check says
    text.append(b, 8);
  }
  expect_byte_error(text, "$Elements claims 1000000000000000 entries");
}

TEST(GmshReaderErrors, AbsurdEntityCount) {
  expect_line_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n1000000000000000 0 0 0\n", 5,
                    "$Entities claims 1000000000000000 entries");
}

}  // namespace gmsh_reader_test
}  // namespace strata::io
