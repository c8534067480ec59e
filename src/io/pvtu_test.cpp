#include "io/pvtu.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "io/test_files.hpp"
#include "mesh/generate.hpp"

namespace strata::io {
namespace pvtu_test {

namespace fs = std::filesystem;
using mesh::Association;

fs::path test_folder() { return test_files::test_folder("strata_pvtu_test"); }

using test_files::write_text;

// The cell field "cell" (Int32: the cell's number plus `first`) and the global "time".
void add_cell_and_global_fields(mesh::Mesh& m, std::int32_t first) {
  std::vector<std::int32_t> ids(m.cell_count());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = first + static_cast<std::int32_t>(i);
  m.add_field({"cell", Association::Cell, DataArray::owned(std::move(ids))});
  m.add_field({"time", Association::Global, DataArray::owned(std::vector<double>{0.5})});
}

// A piece without points or cells that carries `like`'s fields (zero tuples each).
mesh::Mesh empty_like(const mesh::Mesh& like) {
  mesh::Mesh m(mesh::UnstructuredMesh(DataArray::owned(std::vector<float>{}, 3), mesh::CellShape::Tetra,
                                      DataArray::owned(std::vector<std::int32_t>{})));
  for (const auto& field : like.fields().all()) {
    if (field.association == Association::Global) {
      m.add_field(field);
      continue;
    }
    DataArray none = field.data.visit([&](auto view) {
      using T = typename decltype(view)::value_type;
      return DataArray::owned(std::vector<T>{}, field.data.components());
    });
    m.add_field({field.name, field.association, std::move(none)});
  }
  return m;
}

// `m` (an unstructured mesh of Float32 points) moved by `by`, with the same cells and fields.
mesh::Mesh translated(const mesh::Mesh& m, Vec3d by) {
  const auto& cells = std::get<mesh::UnstructuredMesh>(m.geometry());
  std::vector<float> xyz = cells.points().to_vector<float>();
  for (std::size_t i = 0; i < xyz.size(); ++i) xyz[i] += static_cast<float>(by[static_cast<int>(i % 3)]);
  mesh::Mesh out(cells.single_shape()
                     ? mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), *cells.single_shape(),
                                              cells.connectivity())
                     : mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), cells.shapes(), cells.offsets(),
                                              cells.connectivity()));
  for (const auto& field : m.fields().all()) out.add_field(field);
  return out;
}

// Three pieces: tetrahedra, hexahedra beside them (no point in common) and an empty one,
// with the same fields.
std::vector<mesh::Mesh> three_pieces() {
  mesh::Mesh tets = mesh::generate_box({.shape = mesh::BoxShape::Tet, .n = 3});
  add_cell_and_global_fields(tets, 0);
  mesh::Mesh hexes = translated(mesh::generate_box({.shape = mesh::BoxShape::Hex, .n = 2}), {2, 0, 0});
  add_cell_and_global_fields(hexes, 1000);
  mesh::Mesh empty = empty_like(tets);
  std::vector<mesh::Mesh> pieces;
  pieces.push_back(std::move(tets));
  pieces.push_back(std::move(hexes));
  pieces.push_back(std::move(empty));
  return pieces;
}

// The tuples of `merged`'s field of that name, from `first` on, equal `field`'s.
void expect_values_from(const mesh::Mesh& merged, const mesh::Field& field, std::size_t first) {
  const mesh::Field* got = merged.fields().find(field.name, field.association);
  ASSERT_NE(got, nullptr) << field.name;
  EXPECT_EQ(got->data.dtype(), field.data.dtype()) << field.name;
  ASSERT_EQ(got->data.components(), field.data.components()) << field.name;
  for (std::size_t i = 0; i < field.data.size(); ++i)
    for (int c = 0; c < field.data.components(); ++c)
      ASSERT_EQ(got->data.as_double(first + i, c), field.data.as_double(i, c)) << field.name << " tuple " << i;
}

// A hand-written index over `pieces` (Source attributes) declaring the given arrays.
std::string pvtu_text(const std::string& pieces, const std::string& point_data = "",
                      const std::string& type = "PUnstructuredGrid") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"" + type +
         "\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<PUnstructuredGrid GhostLevel=\"0\">\n<PPointData>\n" +
         point_data +
         "</PPointData>\n"
         "<PPoints><PDataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\"/></PPoints>\n" +
         pieces + "</PUnstructuredGrid>\n</VTKFile>\n";
}

// Expects `call` to throw strata::Error whose what() contains every one of `needles`.
template <class F>
void expect_error(F&& call, const std::vector<std::string>& needles) {
  try {
    call();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const auto& needle : needles) EXPECT_NE(what.find(needle), std::string::npos) << what << "\nlacks: " << needle;
  }
}

TEST(Pvtu, PiecePathFollowsParaViewsLayout) {
  EXPECT_EQ(pvtu_piece_path("out/data.pvtu", 2), "out/data/data_2.vtu");
  EXPECT_EQ(pvtu_piece_path("data.pvtu", 0), "data/data_0.vtu");
}

TEST(Pvtu, RoundTripOfThreePiecesWithAnEmptyOne) {
  const fs::path folder = test_folder();
  const std::string path = (folder / "data.pvtu").string();
  const auto pieces = three_pieces();
  write_pvtu(pieces, path);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fs::exists(folder / "data" / fmt::format("data_{}.vtu", i))) << i;

  const PvtuIndex index = read_pvtu_index(path);
  ASSERT_EQ(index.pieces.size(), 3u);
  EXPECT_EQ(index.pieces[1].source, "data/data_1.vtu");
  EXPECT_EQ(fs::path(index.pieces[1].path), folder / "data" / "data_1.vtu");
  EXPECT_EQ(index.points_type, "Float32");
  ASSERT_EQ(index.point_arrays.size(), 2u);  // gauss and distance
  ASSERT_EQ(index.cell_arrays.size(), 1u);
  EXPECT_EQ(index.cell_arrays[0].name, "cell");
  EXPECT_EQ(index.cell_arrays[0].type, "Int32");
  EXPECT_EQ(index.cell_arrays[0].components, 1);

  const mesh::Mesh empty = read_pvtu_piece(index, 2);
  EXPECT_EQ(empty.cell_count(), 0u);
  EXPECT_EQ(empty.point_count(), 0u);

  const mesh::Mesh merged = read_mesh(path);  // dispatches to read_pvtu
  EXPECT_EQ(merged.point_count(), pieces[0].point_count() + pieces[1].point_count());
  EXPECT_EQ(merged.cell_count(), pieces[0].cell_count() + pieces[1].cell_count());
  EXPECT_EQ(merged.fields().size(), pieces[0].fields().size());
  for (const auto& field : pieces[0].fields().all()) expect_values_from(merged, field, 0);
  for (const auto& field : pieces[1].fields().all()) {
    if (field.association == Association::Global) continue;
    const std::size_t first =
        field.association == Association::Point ? pieces[0].point_count() : pieces[0].cell_count();
    expect_values_from(merged, field, first);
  }
  // The points of the second piece follow the first's, and its cells use them.
  const auto shapes = merged.shape_counts();
  EXPECT_EQ(shapes[static_cast<std::size_t>(mesh::CellShape::Tetra)], pieces[0].cell_count());
  EXPECT_EQ(shapes[static_cast<std::size_t>(mesh::CellShape::Hexahedron)], pieces[1].cell_count());
  const Aabb a = merged.bounds(), b = pieces[0].bounds();
  EXPECT_EQ(a.lo.x, b.lo.x);
  EXPECT_EQ(a.hi.z, b.hi.z);
}

// Two boxes of 2 x 2 x 2 hexahedra side by side, written as two pieces that repeat the 9
// points of the face between them; the point field "x" is each point's x.
std::vector<mesh::Mesh> two_boxes_sharing_a_face() {
  std::vector<mesh::Mesh> pieces;
  pieces.push_back(mesh::generate_box({.shape = mesh::BoxShape::Hex, .n = 2}));
  pieces.push_back(translated(pieces[0], {1, 0, 0}));
  for (auto& piece : pieces) {
    const auto xyz = std::get<mesh::UnstructuredMesh>(piece.geometry()).points().view<float>();
    std::vector<float> x(piece.point_count());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = xyz(i, 0);
    piece.add_field({"x", Association::Point, DataArray::owned(std::move(x))});
  }
  return pieces;
}

TEST(Pvtu, PointsThatPiecesShareAreReadAsOnePoint) {
  const fs::path folder = test_folder();
  const std::string path = (folder / "two.pvtu").string();
  const auto pieces = two_boxes_sharing_a_face();
  write_pvtu(pieces, path);
  const mesh::Mesh merged = read_mesh(path);
  EXPECT_EQ(merged.point_count(), 27u + 27u - 9u);
  ASSERT_EQ(merged.cell_count(), 16u);
  // Every point is where it was, once; the second piece's cells use the first's face points.
  const auto& cells = std::get<mesh::UnstructuredMesh>(merged.geometry());
  const auto xyz = cells.points().view<float>();
  std::set<std::array<float, 3>> distinct;
  for (std::size_t i = 0; i < merged.point_count(); ++i) distinct.insert({xyz(i, 0), xyz(i, 1), xyz(i, 2)});
  EXPECT_EQ(distinct.size(), merged.point_count());
  const auto ids = cells.connectivity().view<std::int32_t>();
  std::set<std::int32_t> shared;
  for (std::size_t k = 8 * 8; k < ids.size(); ++k)
    if (xyz(static_cast<std::size_t>(ids(k)), 0) == 1.0f) shared.insert(ids(k));
  EXPECT_EQ(shared.size(), 9u);
  for (std::int32_t id : shared) EXPECT_LT(id, 27);  // the first piece's copies
  // Point fields follow their points.
  const auto x = merged.fields().get("x").data.view<float>();
  for (std::size_t i = 0; i < merged.point_count(); ++i) ASSERT_EQ(x(i), xyz(i, 0)) << i;
}

TEST(Pvtu, PointsRepeatedWithinOnePieceStayApartAndMinusZeroIsZero) {
  const fs::path folder = test_folder();
  auto triangles = [](std::vector<float> xyz, std::vector<std::int32_t> ids) {
    return mesh::Mesh(mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), mesh::CellShape::Triangle,
                                             DataArray::owned(std::move(ids))));
  };
  std::vector<mesh::Mesh> pieces;
  pieces.push_back(triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}));
  // Piece 1 starts at (-0, 0, 0) and repeats (0, -1, 0), as a solver writes a crack.
  pieces.push_back(triangles({-0.0f, 0, 0, 1, 0, 0, 0, -1, 0, 0, -1, 0}, {0, 1, 2, 3, 1, 0}));
  write_pvtu(pieces, (folder / "crack.pvtu").string());
  const mesh::Mesh merged = read_mesh((folder / "crack.pvtu").string());
  EXPECT_EQ(merged.point_count(), 5u);  // the first piece's 3, and both copies of (0, -1, 0)
  const auto ids = std::get<mesh::UnstructuredMesh>(merged.geometry()).connectivity().view<std::int32_t>();
  const std::vector<std::int32_t> second = {ids(3), ids(4), ids(5), ids(6), ids(7), ids(8)};
  EXPECT_EQ(second, (std::vector<std::int32_t>{0, 1, 3, 4, 1, 0}));
}

TEST(Pvtu, WriteMeshWritesOnePieceThatReadsBack) {
  const fs::path folder = test_folder();
  const std::string path = (folder / "one.pvtu").string();
  const mesh::Mesh shell = mesh::generate_shell(2, 2);
  write_mesh(shell, path);
  EXPECT_TRUE(fs::exists(folder / "one" / "one_0.vtu"));
  const PvtuIndex index = read_pvtu_index(path);
  ASSERT_EQ(index.pieces.size(), 1u);
  EXPECT_EQ(index.points_type, "Float64");  // an implicit grid's points are written as Float64
  const mesh::Mesh back = read_mesh(path);
  EXPECT_EQ(back.cell_count(), shell.cell_count());
  EXPECT_EQ(back.point_count(), shell.point_count());
  for (const auto& field : shell.fields().all()) expect_values_from(back, field, 0);
}

TEST(Pvtu, IndexListsPiecesRelativeToItsFolder) {
  const fs::path folder = test_folder();
  const mesh::Mesh box = mesh::generate_box({.n = 2});
  fs::create_directories(folder / "parts");
  const std::string piece = (folder / "parts" / "a.vtu").string();
  write_vtu(box, piece);
  write_pvtu_index((folder / "index.pvtu").string(), {piece}, box);
  const PvtuIndex index = read_pvtu_index((folder / "index.pvtu").string());
  ASSERT_EQ(index.pieces.size(), 1u);
  EXPECT_EQ(index.pieces[0].source, "parts/a.vtu");
  EXPECT_EQ(read_pvtu((folder / "index.pvtu").string()).cell_count(), box.cell_count());
}

TEST(Pvtu, ErrorBadXml) {
  const fs::path path = test_folder() / "bad.pvtu";
  write_text(path,
             "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\">\n<PUnstructuredGrid>\n<Piece "
             "Source=\"a.vtu\">\n</VTKFile>\n");
  expect_error([&] { read_pvtu_index(path.string()); }, {"bad.pvtu:", "XML parse error"});
}

TEST(Pvtu, ErrorNotAPUnstructuredGrid) {
  const fs::path path = test_folder() / "serial.pvtu";
  write_text(path, pvtu_text("<Piece Source=\"a.vtu\"/>\n", "", "UnstructuredGrid"));
  expect_error([&] { read_pvtu_index(path.string()); }, {"serial.pvtu:2", "expected 'PUnstructuredGrid'"});
}

TEST(Pvtu, ErrorNoPiece) {
  const fs::path path = test_folder() / "none.pvtu";
  write_text(path, pvtu_text(""));
  expect_error([&] { read_pvtu_index(path.string()); }, {"none.pvtu:3", "no <Piece> element"});
}

TEST(Pvtu, ErrorPieceWithoutSource) {
  const fs::path path = test_folder() / "nosource.pvtu";
  write_text(path, pvtu_text("<Piece Source=\"a.vtu\"/>\n<Piece/>\n"));
  expect_error([&] { read_pvtu_index(path.string()); }, {"nosource.pvtu:8", "piece 1 has no Source attribute"});
}

TEST(Pvtu, ErrorMalformedDeclaration) {
  const fs::path path = test_folder() / "decl.pvtu";
  write_text(path, pvtu_text("<Piece Source=\"a.vtu\"/>\n", "<PDataArray type=\"Float128\" Name=\"T\"/>\n"));
  expect_error([&] { read_pvtu_index(path.string()); }, {"decl.pvtu:5", "unknown type 'Float128'"});
}

TEST(Pvtu, ErrorMissingPieceFile) {
  const fs::path folder = test_folder();
  write_pvtu(three_pieces(), (folder / "data.pvtu").string());
  fs::remove(folder / "data" / "data_1.vtu");
  expect_error([&] { read_pvtu((folder / "data.pvtu").string()); },
               {"data.pvtu:", "piece 1 (data/data_1.vtu): ", "data_1.vtu: cannot"});
}

TEST(Pvtu, ErrorUnreadablePieceFile) {
  const fs::path folder = test_folder();
  write_text(folder / "parts" / "p0.vtu", "this is no VTK file");
  write_text(folder / "junk.pvtu", pvtu_text("<Piece Source=\"parts/p0.vtu\"/>\n"));
  expect_error([&] { read_pvtu((folder / "junk.pvtu").string()); },
               {"junk.pvtu:7", "piece 0 (parts/p0.vtu): ", "p0.vtu", "not a VTK XML file"});
}

TEST(Pvtu, ErrorPieceArrayOfAnotherType) {
  const fs::path folder = test_folder();
  write_vtu(mesh::generate_box({.n = 2}), (folder / "p0.vtu").string());  // gauss is Float32
  write_text(folder / "typed.pvtu",
             pvtu_text("<Piece Source=\"p0.vtu\"/>\n", "<PDataArray type=\"Float64\" Name=\"gauss\"/>\n"));
  const PvtuIndex index = read_pvtu_index((folder / "typed.pvtu").string());
  expect_error(
      [&] { read_pvtu_piece(index, 0); },
      {"typed.pvtu:", "piece 0 (p0.vtu): point array 'gauss' is Float32 x 1 but the .pvtu declares Float64 x 1"});
}

TEST(Pvtu, ErrorPieceLacksADeclaredArray) {
  const fs::path folder = test_folder();
  write_vtu(mesh::generate_box({.n = 2}), (folder / "p0.vtu").string());
  write_text(folder / "lacks.pvtu",
             pvtu_text("<Piece Source=\"p0.vtu\"/>\n",
                       "<PDataArray type=\"Float32\" Name=\"pressure\" NumberOfComponents=\"3\"/>\n"));
  expect_error([&] { read_pvtu((folder / "lacks.pvtu").string()); },
               {"lacks.pvtu:", "piece 0 (p0.vtu): has no point array 'pressure' (the .pvtu declares Float32 x 3"});
}

TEST(Pvtu, ErrorPiecePointsOfAnotherType) {
  const fs::path folder = test_folder();
  write_vtu(mesh::generate_box({.n = 2, .double_points = true}), (folder / "p0.vtu").string());
  write_text(folder / "points.pvtu", pvtu_text("<Piece Source=\"p0.vtu\"/>\n"));
  expect_error([&] { read_pvtu((folder / "points.pvtu").string()); },
               {"points.pvtu:", "piece 0 (p0.vtu): points are Float64 but the .pvtu declares Float32"});
}

TEST(Pvtu, UndeclaredArraysAreDropped) {
  const fs::path folder = test_folder();
  write_vtu(mesh::generate_box({.n = 2}), (folder / "p0.vtu").string());  // gauss and distance
  write_text(folder / "some.pvtu",
             pvtu_text("<Piece Source=\"p0.vtu\"/>\n", "<PDataArray type=\"Float32\" Name=\"distance\"/>\n"));
  const mesh::Mesh m = read_pvtu((folder / "some.pvtu").string());
  ASSERT_EQ(m.fields().size(), 1u);
  EXPECT_EQ(m.fields().all()[0].name, "distance");
}

TEST(Pvtu, ErrorPieceNumberOutOfRange) {
  const fs::path folder = test_folder();
  write_pvtu(three_pieces(), (folder / "data.pvtu").string());
  const PvtuIndex index = read_pvtu_index((folder / "data.pvtu").string());
  expect_error([&] { read_pvtu_piece(index, 3); }, {"data.pvtu: piece 3 does not exist (the file lists 3)"});
}

TEST(Pvtu, ErrorWritingPiecesWithDifferentFields) {
  const fs::path folder = test_folder();
  auto pieces = three_pieces();
  pieces[1].fields().add({"extra", Association::Cell, DataArray::owned(std::vector<float>(pieces[1].cell_count()))});
  expect_error([&] { write_pvtu(pieces, (folder / "data.pvtu").string()); },
               {"data.pvtu: piece 1 has the cell fields cell (Int32 x 1), extra (Float32 x 1) but piece 0 has cell"});
  EXPECT_FALSE(fs::exists(folder / "data.pvtu"));
}

}  // namespace pvtu_test
}  // namespace strata::io
