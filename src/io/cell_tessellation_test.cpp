#include "io/cell_tessellation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io/owned_array.hpp"
#include "io/vtu_test_support.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/lagrange_cells.hpp"
#include "mesh/topology.hpp"

namespace strata::io {
namespace cell_tessellation_test {

using mesh::Association;

// HEX20 node positions on the unit cube, VTK's order.
std::vector<Vec3d> hex20_nodes() {
  return {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},   {0, 1, 0},   {0, 0, 1},   {1, 0, 1},   {1, 1, 1},
          {0, 1, 1},   {0.5, 0, 0}, {1, 0.5, 0}, {0.5, 1, 0}, {0, 0.5, 0}, {0.5, 0, 1}, {1, 0.5, 1},
          {0.5, 1, 1}, {0, 0.5, 1}, {0, 0, 0.5}, {1, 0, 0.5}, {1, 1, 0.5}, {0, 1, 0.5}};
}

// Two HEX20 side by side along x, sharing the face x = 1 (its 8 nodes once).
struct TwoHexes {
  std::vector<double> xyz;
  CellArrays cells;
};

TwoHexes two_hexes() {
  TwoHexes t;
  std::vector<Vec3d> points;
  std::array<std::vector<std::int64_t>, 2> ids;
  for (int h = 0; h < 2; ++h) {
    for (Vec3d p : hex20_nodes()) {
      p.x += h;
      std::int64_t id = -1;
      for (std::size_t i = 0; i < points.size(); ++i)
        if (length(points[i] - p) < 1e-12) id = static_cast<std::int64_t>(i);
      if (id < 0) id = static_cast<std::int64_t>(points.size()), points.push_back(p);
      ids[h].push_back(id);
    }
    t.cells.add_vtk(25, ids[h]);
  }
  for (const Vec3d& p : points) t.xyz.insert(t.xyz.end(), {p.x, p.y, p.z});
  return t;
}

double quadratic(double x, double y, double z) { return 1 + x * x - 2 * y * z + 3 * z; }

double boundary_area(const mesh::Mesh& m) {
  double area = 0;
  visit_cells(m, [&](const auto& source) {
    mesh::Cell cell;
    for (const mesh::CellFace& f : mesh::exposed_faces(m)) {
      load_cell(source, f.cell, cell);
      const mesh::FaceTable& face = mesh::shape_info(cell.shape).faces[f.local];
      std::vector<Vec3d> p;
      for (int k = 0; k < face.count; ++k) p.push_back(cell.points[face.vertices[k]]);
      area += mesh::cell_measure(face.count == 3 ? mesh::CellShape::Triangle : mesh::CellShape::Quad, p);
    }
  });
  return area;
}

mesh::Mesh as_mesh(Tessellation t) {
  mesh::Mesh m(std::move(t.cells));
  for (auto& f : t.fields) m.add_field(std::move(f));
  return m;
}

TEST(CellTessellation, NeighboursShareTheirAddedFacePointsAndFieldsFollow) {
  TwoHexes t = two_hexes();
  const std::size_t nodes = t.xyz.size() / 3;
  std::vector<double> f;
  std::vector<std::int32_t> g;
  for (std::size_t i = 0; i < nodes; ++i) {
    f.push_back(quadratic(t.xyz[3 * i], t.xyz[3 * i + 1], t.xyz[3 * i + 2]));
    g.push_back(static_cast<std::int32_t>(10 * t.xyz[3 * i]));
  }
  std::vector<mesh::Field> fields = {{"f", Association::Point, owned_array(f)},
                                     {"g", Association::Point, owned_array(g)},
                                     {"block", Association::Cell, owned_array(std::vector<std::int32_t>{7, 9})},
                                     {"note", Association::Global, owned_array(std::vector<double>{1, 2, 3})}};
  Tessellation out = tessellate_cells(owned_array(t.xyz, 3), std::move(t.cells), {}, fields, 1, "two.vtu");
  EXPECT_EQ(out.split_cells, 2u);
  EXPECT_EQ(out.linear_cells, 16u);
  const mesh::Mesh m = as_mesh(std::move(out));
  EXPECT_EQ(m.cell_count(), 16u);
  EXPECT_EQ(m.point_count(), 5u * 3 * 3);  // the 4 x 2 x 2 sub-hexes' lattice: the shared face centre once
  EXPECT_EQ(mesh::exposed_faces(m).size(), 2u * (4 * 2 + 4 * 2 + 2 * 2));
  EXPECT_NEAR(boundary_area(m), 2 * (2 + 2 + 1), 1e-12);
  const auto& points = std::get<mesh::UnstructuredMesh>(m.geometry()).points();
  const DataArray& fv = m.fields().get("f").data;
  const DataArray& gv = m.fields().get("g").data;
  for (std::size_t i = nodes; i < m.point_count(); ++i) {
    const double x = points.as_double(i, 0), y = points.as_double(i, 1), z = points.as_double(i, 2);
    EXPECT_NEAR(fv.as_double(i), quadratic(x, y, z), 1e-12) << i;
    EXPECT_EQ(gv.as_int64(i), std::lround(10 * x)) << i;  // integers interpolate, rounded
  }
  const DataArray& block = m.fields().get("block").data;
  for (std::size_t c = 0; c < 16; ++c) EXPECT_EQ(block.as_int64(c), c < 8 ? 7 : 9);
  EXPECT_EQ(m.fields().find("note", Association::Global)->data.size(), 3u);
}

TEST(CellTessellation, LevelZeroKeepsTheCorners) {
  TwoHexes t = two_hexes();
  const mesh::Mesh m = as_mesh(tessellate_cells(owned_array(t.xyz, 3), std::move(t.cells), {}, {}, 0, "two.vtu"));
  EXPECT_EQ(m.cell_count(), 2u);
  EXPECT_EQ(m.point_count(), t.xyz.size() / 3);  // nothing added (the mid-edge nodes stay, unused)
}

// One TETRA10 or HEX20 whose mid-edge nodes sit on the sphere through its corners.
double curved_area(std::uint8_t type, int level) {
  std::vector<Vec3d> nodes;
  std::vector<std::array<int, 2>> edges;
  if (type == 24) {
    nodes = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    edges = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  } else {
    nodes = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
    edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  }
  const double radius = std::sqrt(3.0);
  for (const auto& e : edges) {
    const Vec3d mid = 0.5 * (nodes[e[0]] + nodes[e[1]]);
    nodes.push_back(mid * (radius / length(mid)));
  }
  std::vector<double> xyz;
  std::vector<std::int64_t> ids;
  for (const Vec3d& p : nodes)
    xyz.insert(xyz.end(), {p.x, p.y, p.z}), ids.push_back(static_cast<std::int64_t>(ids.size()));
  CellArrays cells;
  cells.add_vtk(type, ids);
  return boundary_area(as_mesh(tessellate_cells(owned_array(xyz, 3), std::move(cells), {}, {}, level, "curved")));
}

TEST(CellTessellation, CurvedCellsHaveMoreBoundaryAtLevelOne) {
  for (std::uint8_t type : {24, 25}) {
    const double flat = curved_area(type, 0), curved = curved_area(type, 1);
    EXPECT_GT(curved, flat * 1.05) << int(type);
    EXPECT_LT(curved, 4 * std::numbers::pi * 3) << int(type);  // still inside the sphere's area
  }
}

// Expects tessellate_cells of `cells` over 4 points to fail naming the file, the cell and `needle`.
void expect_error(CellArrays cells, const std::string& needle, const PolyhedronFaces& faces = {}) {
  const std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  try {
    tessellate_cells(owned_array(xyz, 3), std::move(cells), faces, {}, 1, "bad.vtu");
    ADD_FAILURE() << "no error; expected " << needle;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.vtu: cell 1", 0), 0u) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(CellTessellation, BadCellsAreNamed) {
  const std::vector<std::int64_t> tet = {0, 1, 2, 3};
  auto with = [&](std::uint8_t type, std::vector<std::int64_t> ids) {
    CellArrays cells;
    cells.add_vtk(10, tet);
    cells.add_vtk(type, ids);
    return cells;
  };
  expect_error(with(24, {0, 1, 2, 3, 0, 1, 2, 3, 0}),
               "(quadratic tetra): it has 9 point ids (a quadratic tetra has 10)");
  expect_error(with(22, {0, 1, 2, 3, 0, 7}), "is point id 7, but there are 4 points");
  expect_error(with(10, {0, 1, 2}), "(tetra): it has 3 point ids");
  expect_error(with(7, {0, 1, 2}), "VTK cell type 7, which strata does not read");
  expect_error(with(42, {0, 1, 2, 3}), "it has no faces");
  // A tetrahedron whose last face repeats the first instead of closing it.
  PolyhedronFaces open{{0, 0, 17}, {4, 3, 0, 2, 1, 3, 0, 1, 3, 3, 1, 2, 3, 3, 2, 0, 1}};
  expect_error(with(42, {0, 1, 2, 3}), "it is not closed: the edge between its points", open);
  PolyhedronFaces stranger{{0, 0, 17}, {4, 3, 0, 2, 1, 3, 0, 1, 3, 3, 1, 2, 3, 3, 2, 0, 9}};
  expect_error(with(42, {0, 1, 2, 3}), "face 3 names point 9, which is not among the cell's points", stranger);
}

TEST(CellTessellation, HigherLevelsStayConformingAndInterpolateWithTheShapeFunctions) {
  for (int level : {2, 3}) {
    SCOPED_TRACE(::testing::Message() << "level " << level);
    TwoHexes t = two_hexes();
    const std::size_t nodes = t.xyz.size() / 3;
    std::vector<double> f;
    for (std::size_t i = 0; i < nodes; ++i) f.push_back(quadratic(t.xyz[3 * i], t.xyz[3 * i + 1], t.xyz[3 * i + 2]));
    std::vector<mesh::Field> fields = {{"f", Association::Point, owned_array(f)}};
    Tessellation out = tessellate_cells(owned_array(t.xyz, 3), std::move(t.cells), {}, fields, level, "two.vtu");
    const std::size_t per_axis = std::size_t{1} << level;  // sub-hexes along a cell's edge
    EXPECT_EQ(out.linear_cells, 2 * per_axis * per_axis * per_axis);
    const mesh::Mesh m = as_mesh(std::move(out));
    // the lattice of 2n x n x n sub-hexes: the shared face's points once
    EXPECT_EQ(m.point_count(), (2 * per_axis + 1) * (per_axis + 1) * (per_axis + 1));
    EXPECT_EQ(mesh::exposed_faces(m).size(), 2 * per_axis * per_axis * 5);
    EXPECT_NEAR(boundary_area(m), 2 * (2 + 2 + 1), 1e-9);
    const auto& points = std::get<mesh::UnstructuredMesh>(m.geometry()).points();
    const DataArray& fv = m.fields().get("f").data;
    for (std::size_t i = nodes; i < m.point_count(); ++i)
      EXPECT_NEAR(fv.as_double(i), quadratic(points.as_double(i, 0), points.as_double(i, 1), points.as_double(i, 2)),
                  1e-9)
          << i;
  }
}

TEST(CellTessellation, LagrangeCellsTakeTheirDegreesFromTheFileOrTheirCount) {
  // A Lagrange quadrilateral of degrees (3, 1): 8 nodes, 3 quads; HigherOrderDegrees says so.
  const std::vector<double> xyz = {0, 0, 0, 3, 0, 0, 3, 1, 0, 0, 1, 0, 1, 0, 0, 2, 0, 0, 1, 1, 0, 2, 1, 0};
  auto read = [&](std::vector<double> degrees, std::size_t ids) {
    CellArrays cells;
    std::vector<std::int64_t> v(ids);
    for (std::size_t k = 0; k < ids; ++k) v[k] = static_cast<std::int64_t>(k);
    cells.add_vtk(mesh::kVtkLagrangeQuadrilateral, v);
    std::vector<mesh::Field> fields;
    if (!degrees.empty()) fields.push_back({"HigherOrderDegrees", Association::Cell, owned_array(degrees, 3)});
    return tessellate_cells(owned_array(xyz, 3), std::move(cells), {}, std::move(fields), 1, "lagrange.vtu");
  };
  const Tessellation out = read({3, 1, 1}, 8);
  EXPECT_EQ(out.linear_cells, 3u);
  EXPECT_TRUE(out.fields.empty());  // (HigherOrderDegrees describes the cells that were split)
  const std::vector<std::pair<std::vector<double>, std::string>> bad = {
      {{}, "lagrange.vtu: cell 0 (Lagrange quadrilateral): it has 8 points, which no order gives"},
      {{2, 2, 1}, "lagrange.vtu: cell 0 (Lagrange quadrilateral): it has 8 points, but its HigherOrderDegrees (2, 2, 1)"},
      {{0, 8, 1}, "lagrange.vtu: cell 0 (Lagrange quadrilateral): its HigherOrderDegrees are (0, 8, 1)"}};
  for (const auto& [degrees, needle] : bad) {
    try {
      read(degrees, 8);
      ADD_FAILURE() << "no error; expected " << needle;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(needle, 0), 0u) << e.what();
    }
  }
}

TEST(CellTessellation, ACellTooFineToHoldIsRefusedBeforeItIsSplit) {
  // A Lagrange hexahedron of degrees 100 x 100 x 60 at level 4: 600,000 x 512 hexahedra.
  const std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  CellArrays cells;
  cells.add_vtk(mesh::kVtkLagrangeHexahedron, std::vector<std::int64_t>(101 * 101 * 61, 0));
  std::vector<mesh::Field> fields = {
      {"HigherOrderDegrees", Association::Cell, owned_array(std::vector<double>{100, 100, 60}, 3)}};
  try {
    tessellate_cells(owned_array(xyz, 3), std::move(cells), {}, std::move(fields), 4, "fine.vtu");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("fine.vtu: cell 0 (Lagrange hexahedron): at subdivision level 4 it would "
                                          "make 307200000 linear cells",
                                          0),
              0u)
        << e.what();
  }
}

TEST(CellTessellation, VtuPolyhedraComeWithTheirFaces) {
  // The unit cube as one polyhedron (faces outward), and a tetrahedron beside it.
  std::string text = testing::ascii_vtu(9, 2, "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1 2 0 0",
                                        "0 1 2 3 4 5 6 7 1 8 2 5", "8 12", "42 10");
  const std::string faces =
      "<DataArray type=\"Int64\" Name=\"faces\" format=\"ascii\">\n"
      "6 4 0 3 2 1 4 4 5 6 7 4 0 1 5 4 4 1 2 6 5 4 2 3 7 6 4 3 0 4 7\n</DataArray>\n"
      "<DataArray type=\"Int64\" Name=\"faceoffsets\" format=\"ascii\">\n31 -1\n</DataArray>\n";
  text.replace(text.find("</Cells>"), 0, faces);
  std::vector<std::string> warnings;
  ReadOptions options;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  static std::string kept;
  kept = text;
  const mesh::Mesh m = read_vtu_buffer(testing::buffer_of(kept), options);
  EXPECT_EQ(m.cell_count(), 7u);
  EXPECT_EQ(m.point_count(), 10u);
  EXPECT_NEAR(boundary_area(m), 6 + 3 * 0.5 + std::sqrt(3.0) / 2,
              1e-9);  // (the tet's face on the cube's is no shared face)
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "t.vtu: 1 nonlinear or polyhedral cell tessellated into 6 linear cells (subdivision level 1)");
}

}  // namespace cell_tessellation_test
}  // namespace strata::io
