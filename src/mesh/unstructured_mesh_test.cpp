#include "mesh/unstructured_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mesh/analytic_fields.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"
#include "mesh/mesh.hpp"
#include "mesh/topology.hpp"

namespace strata::mesh {
namespace unstructured_mesh_test {

// A solver's node record: coordinates and state interleaved (array-of-structs).
struct SolverNode {
  double x, y, z;
  float pressure;
  std::int32_t id;
};

// Summary of everything downstream code computes from a mesh.
struct Summary {
  std::size_t faces, boundary;
  double volume, pressure_lo, pressure_hi;
  Aabb bounds;
};

Summary summarize(const Mesh& mesh) {
  Summary s{};
  const auto faces = unique_faces(mesh);
  s.faces = faces.size();
  s.boundary = boundary_faces(faces).size();
  std::vector<double> v(mesh.cell_count());
  for_each_cell(mesh, [&](std::size_t c, const Cell& cell) { v[c] = cell_measure(cell.shape, cell.coordinates()); });
  for (double x : v) s.volume += x;
  std::tie(s.pressure_lo, s.pressure_hi) = value_range(mesh.fields().get("pressure").data, 0);
  s.bounds = mesh.bounds();
  return s;
}

TEST(SolverLayouts, ArrayOfStructsAndStructOfArraysGiveIdenticalResults) {
  BoxOptions o;
  o.shape = BoxShape::Mixed;
  o.n = 5;
  o.jitter = 0.1;
  const Mesh box = generate_box(o);
  const auto& grid = std::get<UnstructuredMesh>(box.geometry());
  const std::size_t n = grid.point_count();

  // The same nodes in the two layouts a solver might keep them in.
  std::vector<SolverNode> aos(n);
  std::vector<double> xs(n), ys(n), zs(n);
  std::vector<float> pressure(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = grid.points().as_double(i, 0), y = grid.points().as_double(i, 1), z = grid.points().as_double(i, 2);
    aos[i] = {x, y, z, static_cast<float>(x * y - z), static_cast<std::int32_t>(i)};
    xs[i] = x;
    ys[i] = y;
    zs[i] = z;
    pressure[i] = aos[i].pressure;
  }
  auto make = [&](DataArray points, DataArray p) {
    Mesh mesh(UnstructuredMesh(points, grid.shapes(), grid.offsets(), grid.connectivity()));
    mesh.add_field({"pressure", Association::Point, p});
    return mesh;
  };
  const Mesh from_aos = make(DataArray(ArrayView<double>::strided(&aos[0].x, n, 3, sizeof(SolverNode))),
                             DataArray(ArrayView<float>::strided(&aos[0].pressure, n, 1, sizeof(SolverNode))));
  const Mesh from_soa =
      make(DataArray(ArrayView<double>::soa({xs.data(), ys.data(), zs.data()}, n)), DataArray::external(pressure.data(), n));
  // Zero copy: the points and the field stay in the solver's memory, merely viewed.
  EXPECT_EQ(from_aos.memory().viewed, n * (3 * sizeof(double) + sizeof(float)));
  EXPECT_EQ(from_soa.memory().viewed, n * (3 * sizeof(double) + sizeof(float)));

  const Summary a = summarize(from_aos), b = summarize(from_soa);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.boundary, b.boundary);
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_NEAR(a.volume, 1.0, 1e-9);
  EXPECT_EQ(a.pressure_lo, b.pressure_lo);
  EXPECT_EQ(a.pressure_hi, b.pressure_hi);
  EXPECT_EQ(a.bounds.lo, b.bounds.lo);
  EXPECT_EQ(a.bounds.hi, b.bounds.hi);
}

Mesh one_tet(std::vector<float>& xyz, std::vector<std::int32_t>& conn) {
  return Mesh(UnstructuredMesh(DataArray::external(xyz.data(), xyz.size() / 3, 3), CellShape::Tetra,
                               DataArray::external(conn.data(), conn.size())));
}

TEST(UnstructuredMesh, VerifyRejectsBadIdsAndCoordinates) {
  std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<std::int32_t> conn = {0, 1, 2, 3};
  EXPECT_NO_THROW(std::get<UnstructuredMesh>(one_tet(xyz, conn).geometry()).verify("t.vtu"));
  conn[2] = 4;
  try {
    std::get<UnstructuredMesh>(one_tet(xyz, conn).geometry()).verify("t.vtu");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "t.vtu: cell 0 refers to point 4, but there are 4 points");
  }
  conn[2] = 2;
  xyz[4] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(std::get<UnstructuredMesh>(one_tet(xyz, conn).geometry()).verify("t.vtu"), Error);
}

TEST(UnstructuredMesh, VerifyRejectsBadShapesAndOffsets) {
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::vector<std::int64_t> conn = {0, 1, 2, 3, 0, 1, 2};
  std::vector<std::uint8_t> shapes = {10, 5};
  std::vector<std::int64_t> offsets = {0, 4, 7};
  auto check = [&](const char* expected) {
    const UnstructuredMesh m(DataArray::external(xyz.data(), 4, 3), DataArray::external(shapes.data(), 2),
                             DataArray::external(offsets.data(), 3), DataArray::external(conn.data(), conn.size()));
    try {
      m.verify("m.vtu");
      if (expected) ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      if (!expected) ADD_FAILURE() << e.what();
      else EXPECT_STREQ(e.what(), expected);
    }
  };
  check(nullptr);
  shapes[1] = 42;
  check("m.vtu: cell 1 has unknown cell type 42");
  shapes[1] = 9;
  check("m.vtu: cell 1 (quad) has 3 vertices, expected 4");
  shapes[1] = 5;
  offsets[1] = 5;
  offsets[2] = 4;
  check("m.vtu: offsets end at 4 but connectivity has 7 ids");
  EXPECT_THROW(UnstructuredMesh(DataArray::external(xyz.data(), 4, 3), CellShape::Tetra,
                                DataArray::external(conn.data(), conn.size())),
               Error);  // 7 ids are not whole tetrahedra
}

TEST(Generators, SpheresCarryMaterials) {
  const Mesh mesh = generate_spheres(12);
  const auto& material = mesh.fields().get("material");
  EXPECT_EQ(material.association, Association::Cell);
  const auto [lo, hi] = value_range(material.data, 0);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 3);
  EXPECT_EQ(mesh.cell_count(), 6u * 12 * 12 * 12);
}

TEST(Generators, BoxFieldsMatchTheirFormulas) {
  BoxOptions o;
  o.n = 4;
  o.shape = BoxShape::Hex;
  const Mesh mesh = generate_box(o);
  const auto& d = mesh.fields().get("distance").data;
  EXPECT_NEAR(d.as_double(0), std::sqrt(0.75), 1e-6);  // the corner (0,0,0)
  EXPECT_NEAR(mesh.fields().get("gauss").data.as_double(0), gauss_field({0, 0, 0}), 1e-6);
  EXPECT_THROW(mesh.fields().get("nope"), Error);
}

}  // namespace unstructured_mesh_test
}  // namespace strata::mesh
