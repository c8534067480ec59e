// Blueprint descriptions to meshes: zero copy proven by addresses and by edits that show
// through the mesh, every shape, mixed, uniform, shell, vector fields, and every message.
#include "insitu/blueprint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <functional>

#include "mesh/cell_geometry.hpp"
#include "mesh/cell_shape.hpp"

namespace strata::insitu {
namespace blueprint_test {

using mesh::Association;
using mesh::CellShape;
using ::testing::HasSubstr;

// Two tetrahedra sharing the face (1, 2, 3), in a solver's own struct-of-arrays memory.
struct TwoTets {
  std::vector<double> x = {0, 1, 0, 0, 1}, y = {0, 0, 1, 0, 1}, z = {0, 0, 0, 1, 1};
  std::vector<std::int32_t> connectivity = {0, 1, 2, 3, 1, 2, 3, 4};
  std::vector<double> temperature = {10, 20, 30, 40, 50};
  std::vector<float> pressure = {1.5f, 2.5f};

  Node describe() const {
    Node root;
    root["state/cycle"] = 7;
    root["state/time"] = 0.25;
    root["coordsets/coords/type"] = "explicit";
    root["coordsets/coords/values/x"].set_external(x);
    root["coordsets/coords/values/y"].set_external(y);
    root["coordsets/coords/values/z"].set_external(z);
    root["topologies/mesh/type"] = "unstructured";
    root["topologies/mesh/coordset"] = "coords";
    root["topologies/mesh/elements/shape"] = "tet";
    root["topologies/mesh/elements/connectivity"].set_external(connectivity);
    root["fields/temperature/association"] = "vertex";
    root["fields/temperature/topology"] = "mesh";
    root["fields/temperature/values"].set_external(temperature);
    root["fields/pressure/association"] = "element";
    root["fields/pressure/topology"] = "mesh";
    root["fields/pressure/values"].set_external(pressure);
    return root;
  }
};

const mesh::UnstructuredMesh& cells_of(const Published& published) {
  return std::get<mesh::UnstructuredMesh>(published.mesh.geometry());
}

const void* base(const DataArray& array, int component = 0) { return array.layout().base[component]; }

/// The message a description fails with; checks that verify_blueprint and from_blueprint agree.
std::string failure(const Node& root, std::string_view topology = {}) {
  std::string report;
  if (verify_blueprint(root, report, topology)) return "(no error; verify says: " + report + ")";
  try {
    from_blueprint(root, topology);
  } catch (const Error& e) {
    EXPECT_EQ(report, e.what());
  }
  return report;
}

TEST(BlueprintZeroCopy, StructOfArraysIsViewedInPlace) {
  TwoTets solver;
  const Node root = solver.describe();
  const Published published = from_blueprint(root);
  EXPECT_TRUE(published.copies.empty()) << published.copies.front();
  EXPECT_EQ(published.cycle, 7);
  EXPECT_EQ(published.time, 0.25);
  EXPECT_EQ(published.topology, "mesh");
  const auto& cells = cells_of(published);
  EXPECT_EQ(cells.single_shape(), CellShape::Tetra);
  EXPECT_EQ(published.mesh.cell_count(), 2u);
  EXPECT_EQ(published.mesh.point_count(), 5u);
  // The mesh's arrays are the solver's.
  EXPECT_EQ(base(cells.points(), 0), solver.x.data());
  EXPECT_EQ(base(cells.points(), 1), solver.y.data());
  EXPECT_EQ(base(cells.points(), 2), solver.z.data());
  EXPECT_EQ(base(cells.connectivity()), solver.connectivity.data());
  EXPECT_EQ(base(published.mesh.fields().get("temperature").data), solver.temperature.data());
  EXPECT_EQ(published.mesh.fields().find("pressure", Association::Cell)->data.dtype(), DType::Float32);
  EXPECT_EQ(published.mesh.memory().viewed,
            5 * 3 * sizeof(double) + 8 * sizeof(std::int32_t) + 5 * sizeof(double) + 2 * sizeof(float));
  // The solver moves a point and updates a value: the mesh sees both.
  EXPECT_EQ(published.mesh.bounds().hi.x, 1.0);
  solver.x[4] = 10;
  solver.temperature[3] = 42;
  EXPECT_EQ(published.mesh.bounds().hi.x, 10.0);
  EXPECT_EQ(published.mesh.fields().get("temperature").data.as_double(3), 42.0);
}

TEST(BlueprintZeroCopy, ArrayOfStructsIsViewedThroughTheStride) {
  struct SolverNode {
    double x, y, z;
    float temperature;
    std::int32_t id;
  };
  std::vector<SolverNode> nodes = {{0, 0, 0, 1, 0}, {1, 0, 0, 2, 1}, {0, 1, 0, 3, 2}, {0, 0, 1, 4, 3}};
  std::vector<std::int64_t> tet = {0, 1, 2, 3};
  const auto* first = reinterpret_cast<const double*>(nodes.data());
  Node root;
  root["coordsets/coords/type"] = "explicit";
  root["coordsets/coords/values/x"].set_external(first, nodes.size(), offsetof(SolverNode, x), sizeof(SolverNode));
  root["coordsets/coords/values/y"].set_external(first, nodes.size(), offsetof(SolverNode, y), sizeof(SolverNode));
  root["coordsets/coords/values/z"].set_external(first, nodes.size(), offsetof(SolverNode, z), sizeof(SolverNode));
  root["topologies/mesh/type"] = "unstructured";
  root["topologies/mesh/coordset"] = "coords";
  root["topologies/mesh/elements/shape"] = "tet";
  root["topologies/mesh/elements/connectivity"].set_external(tet);
  root["fields/temperature/association"] = "vertex";
  root["fields/temperature/topology"] = "mesh";
  root["fields/temperature/values"].set_external(&nodes[0].temperature, nodes.size(), 0, sizeof(SolverNode));

  const Published published = from_blueprint(root);
  EXPECT_TRUE(published.copies.empty());
  const DataArray& points = cells_of(published).points();
  EXPECT_EQ(base(points), &nodes[0].x);
  EXPECT_EQ(base(points, 2), &nodes[0].z);
  EXPECT_EQ(points.layout().stride, static_cast<std::ptrdiff_t>(sizeof(SolverNode)));
  const DataArray& temperature = published.mesh.fields().get("temperature").data;
  EXPECT_EQ(base(temperature), &nodes[0].temperature);
  nodes[1].y = -3;
  nodes[2].temperature = 99;
  EXPECT_EQ(published.mesh.bounds().lo.y, -3.0);
  EXPECT_EQ(temperature.as_double(2), 99.0);
}

TEST(BlueprintZeroCopy, TwoDimensionalMeshesViewXAndYAndGetZerosForZ) {
  std::vector<float> x = {0, 1, 1, 0}, y = {0, 0, 1, 1};
  std::vector<std::int32_t> quad = {0, 1, 2, 3};
  Node root;
  root["coordsets/coords/type"] = "explicit";
  root["coordsets/coords/values/x"].set_external(x);
  root["coordsets/coords/values/y"].set_external(y);
  root["topologies/mesh/type"] = "unstructured";
  root["topologies/mesh/coordset"] = "coords";
  root["topologies/mesh/elements/shape"] = "quad";
  root["topologies/mesh/elements/connectivity"].set_external(quad);
  const Published published = from_blueprint(root);
  ASSERT_EQ(published.copies.size(), 1u);
  EXPECT_THAT(published.copies[0], HasSubstr("coordsets/coords/values/z: missing (2D)"));
  const DataArray& points = cells_of(published).points();
  EXPECT_EQ(points.dtype(), DType::Float32);
  EXPECT_EQ(base(points, 0), x.data());
  EXPECT_EQ(base(points, 1), y.data());
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(points.as_double(i, 2), 0.0);
  x[1] = 5;
  EXPECT_EQ(published.mesh.bounds().hi.x, 5.0);
  EXPECT_EQ(published.mesh.bounds().hi.z, 0.0);
}

TEST(BlueprintZeroCopy, CoordinatesOfDifferentTypesAreCopied) {
  std::vector<double> x = {0, 1, 0, 0};
  std::vector<float> y = {0, 0, 1, 0};
  std::vector<std::int32_t> z = {0, 0, 0, 1};
  std::vector<std::int32_t> tet = {0, 1, 2, 3};
  Node root;
  root["coordsets/coords/type"] = "explicit";
  root["coordsets/coords/values/x"].set_external(x);
  root["coordsets/coords/values/y"].set_external(y);
  root["coordsets/coords/values/z"].set_external(z);
  root["topologies/mesh/type"] = "unstructured";
  root["topologies/mesh/coordset"] = "coords";
  root["topologies/mesh/elements/shape"] = "tet";
  root["topologies/mesh/elements/connectivity"].set_external(tet);
  const Published published = from_blueprint(root);
  ASSERT_EQ(published.copies.size(), 1u);
  EXPECT_THAT(published.copies[0], HasSubstr("coordsets/coords/values: x, y, z differ in type or stride"));
  const DataArray& points = cells_of(published).points();
  EXPECT_TRUE(points.owns_memory());
  EXPECT_EQ(points.dtype(), DType::Float64);
  EXPECT_EQ(points.as_double(2, 1), 1.0);
  EXPECT_EQ(points.as_double(3, 2), 1.0);
}

TEST(BlueprintShapes, EveryShapeKeepsItsVtkNodeOrder) {
  struct Case {
    const char* name;
    CellShape shape;
  };
  for (const Case& c :
       {Case{"point", CellShape::Vertex}, Case{"line", CellShape::Line}, Case{"tri", CellShape::Triangle},
        Case{"quad", CellShape::Quad}, Case{"tet", CellShape::Tetra}, Case{"hex", CellShape::Hexahedron},
        Case{"wedge", CellShape::Wedge}, Case{"pyramid", CellShape::Pyramid}}) {
    SCOPED_TRACE(c.name);
    // One cell at the shape's parametric vertices, listed backwards so the order shows.
    const auto& info = mesh::shape_info(c.shape);
    std::vector<double> x, y, z;
    std::vector<std::int64_t> ids;
    for (int k = 0; k < info.vertex_count; ++k) {
      x.push_back(info.parametric[k].x);
      y.push_back(info.parametric[k].y);
      z.push_back(info.parametric[k].z);
      ids.push_back(info.vertex_count - 1 - k);
    }
    Node root;
    root["coordsets/coords/type"] = "explicit";
    root["coordsets/coords/values/x"].set_external(x);
    root["coordsets/coords/values/y"].set_external(y);
    root["coordsets/coords/values/z"].set_external(z);
    root["topologies/mesh/type"] = "unstructured";
    root["topologies/mesh/coordset"] = "coords";
    root["topologies/mesh/elements/shape"] = c.name;
    root["topologies/mesh/elements/connectivity"].set_external(ids);
    const Published published = from_blueprint(root);
    EXPECT_TRUE(published.copies.empty());
    EXPECT_EQ(cells_of(published).single_shape(), c.shape);
    EXPECT_EQ(published.mesh.cell_count(), 1u);
    EXPECT_EQ(published.mesh.dimension(), info.dimension);
    mesh::CellIds cell;
    mesh::visit_cells(published.mesh, [&](const auto& source) { source.get(0, cell); });
    ASSERT_EQ(cell.count, info.vertex_count);
    for (int k = 0; k < cell.count; ++k) EXPECT_EQ(cell.ids[k], ids[k]);
  }
}

// Blueprint numbers wedges as VTK does (triangle 0 1 2, triangle 3 4 5, edges 0-3, 1-4,
// 2-5), but Conduit's own face tables and examples take 0 1 2 counter-clockwise seen from
// 3 4 5, the mirror image of VTK's positive wedge. strata passes the ids through as they
// are (as Ascent does), so such a wedge measures negative here; docs/blueprint.md says so.
TEST(BlueprintShapes, WedgesKeepTheSolversHandedness) {
  // The unit prism along y, numbered as Conduit's examples number it.
  std::vector<double> x = {0, 0, 1, 0, 0, 1}, y = {0, 0, 0, 1, 1, 1}, z = {0, 1, 0, 0, 1, 0};
  auto measure = [&](std::vector<std::int32_t> ids) {
    Node root;
    root["coordsets/coords/type"] = "explicit";
    root["coordsets/coords/values/x"].set_external(x);
    root["coordsets/coords/values/y"].set_external(y);
    root["coordsets/coords/values/z"].set_external(z);
    root["topologies/mesh/type"] = "unstructured";
    root["topologies/mesh/coordset"] = "coords";
    root["topologies/mesh/elements/shape"] = "wedge";
    root["topologies/mesh/elements/connectivity"].set_external(ids);
    const Published published = from_blueprint(root);
    double volume = 0;
    mesh::visit_cells(published.mesh, [&](const auto& source) {
      mesh::Cell cell;
      mesh::load_cell(source, 0, cell);
      volume = mesh::cell_measure(cell.shape, cell.coordinates());
    });
    return volume;
  };
  EXPECT_NEAR(measure({0, 1, 2, 3, 4, 5}), -0.5, 1e-12);  // Conduit's handedness
  EXPECT_NEAR(measure({0, 2, 1, 3, 5, 4}), 0.5, 1e-12);   // VTK's
}

// A tet, a hex, a wedge and a pyramid over the 12 points of a 3 x 2 x 2 lattice, with the
// solver's own shape ids.
struct MixedCells {
  std::vector<double> x = {0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
  std::vector<double> y = {0, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, 1};
  std::vector<double> z = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};
  std::vector<std::int32_t> shapes = {4, 1, 2, 3};
  std::vector<std::int32_t> sizes = {4, 8, 6, 5};
  std::vector<std::int32_t> offsets = {0, 4, 12, 18};
  std::vector<std::int32_t> connectivity = {1, 2, 4, 7,                // tet
                                            0, 1, 4, 3, 6, 7,  10, 9,  // hex
                                            1, 2, 4, 7, 8, 10,         // wedge
                                            1, 2, 5, 4, 8};            // pyramid

  Node describe(bool with_offsets) const {
    Node root;
    root["coordsets/coords/type"] = "explicit";
    root["coordsets/coords/values/x"].set_external(x);
    root["coordsets/coords/values/y"].set_external(y);
    root["coordsets/coords/values/z"].set_external(z);
    root["topologies/mesh/type"] = "unstructured";
    root["topologies/mesh/coordset"] = "coords";
    Node& elements = root["topologies/mesh/elements"];
    elements["shape"] = "mixed";
    elements["shape_map/hex"] = 1;
    elements["shape_map/wedge"] = 2;
    elements["shape_map/pyramid"] = 3;
    elements["shape_map/tet"] = 4;
    elements["shapes"].set_external(shapes);
    elements["sizes"].set_external(sizes);
    if (with_offsets) elements["offsets"].set_external(offsets);
    elements["connectivity"].set_external(connectivity);
    root["fields/id/association"] = "element";
    root["fields/id/topology"] = "mesh";
    root["fields/id/values"] = std::vector<std::int64_t>{100, 101, 102, 103};
    return root;
  }
};

TEST(BlueprintShapes, MixedTranslatesShapeIdsAndViewsTheConnectivity) {
  MixedCells solver;
  for (bool with_offsets : {true, false}) {
    SCOPED_TRACE(with_offsets ? "offsets given" : "offsets from sizes");
    const Published published = from_blueprint(solver.describe(with_offsets));
    const auto& cells = cells_of(published);
    EXPECT_FALSE(cells.single_shape());
    EXPECT_EQ(base(cells.connectivity()), solver.connectivity.data());
    EXPECT_EQ(base(cells.points()), solver.x.data());
    // The shapes and offsets are strata's own (translated); nothing else is copied.
    ASSERT_EQ(published.copies.size(), 2u);
    EXPECT_THAT(published.copies[0], HasSubstr("topologies/mesh/elements/shapes: translated"));
    EXPECT_THAT(published.copies[1], HasSubstr("topologies/mesh/elements/offsets: 5 offsets derived"));
    const auto counts = published.mesh.shape_counts();
    for (CellShape shape : {CellShape::Tetra, CellShape::Hexahedron, CellShape::Wedge, CellShape::Pyramid})
      EXPECT_EQ(counts[static_cast<int>(shape)], 1u);
    mesh::CellIds cell;
    mesh::visit_cells(published.mesh, [&](const auto& source) {
      EXPECT_EQ(source.shape(2), CellShape::Wedge);
      source.get(3, cell);
    });
    EXPECT_EQ(cell.shape, CellShape::Pyramid);
    EXPECT_EQ(std::vector<std::int64_t>(cell.ids.begin(), cell.ids.begin() + cell.count),
              (std::vector<std::int64_t>{1, 2, 5, 4, 8}));
    EXPECT_EQ(published.mesh.fields().find("id", Association::Cell)->data.as_int64(3), 103);
  }
}

TEST(BlueprintTopologies, UniformGridFromItsCoordset) {
  std::vector<float> temperature(11 * 11 * 11);
  for (std::size_t i = 0; i < temperature.size(); ++i) temperature[i] = static_cast<float>(i);
  Node root;
  root["coordsets/grid/type"] = "uniform";
  root["coordsets/grid/dims/i"] = 11;
  root["coordsets/grid/dims/j"] = 11;
  root["coordsets/grid/dims/k"] = 11;
  root["coordsets/grid/origin/x"] = -1.0;
  root["coordsets/grid/origin/y"] = 0;
  root["coordsets/grid/origin/z"] = 2.0;
  root["coordsets/grid/spacing/dx"] = 0.1;
  root["coordsets/grid/spacing/dy"] = 0.2;
  root["coordsets/grid/spacing/dz"] = 0.5;
  root["topologies/cells/type"] = "uniform";
  root["topologies/cells/coordset"] = "grid";
  root["fields/temperature/association"] = "vertex";
  root["fields/temperature/topology"] = "cells";
  root["fields/temperature/values"].set_external(temperature);
  const Published published = from_blueprint(root);
  EXPECT_TRUE(published.copies.empty());
  const auto& grid = std::get<mesh::UniformGrid>(published.mesh.geometry());
  EXPECT_EQ(grid.dims(), (std::array<std::int64_t, 3>{11, 11, 11}));
  EXPECT_EQ(published.mesh.point_count(), 1331u);
  EXPECT_EQ(published.mesh.cell_count(), 1000u);
  const Aabb box = published.mesh.bounds();
  EXPECT_DOUBLE_EQ(box.lo.x, -1.0);
  EXPECT_DOUBLE_EQ(box.hi.x, 0.0);
  EXPECT_DOUBLE_EQ(box.hi.y, 2.0);
  EXPECT_DOUBLE_EQ(box.hi.z, 7.0);
  EXPECT_EQ(base(published.mesh.fields().get("temperature").data), temperature.data());

  // Blueprint's defaults: origin 0, spacing 1.
  root.remove("coordsets/grid/origin");
  root.remove("coordsets/grid/spacing");
  const Aabb unit = from_blueprint(root).mesh.bounds();
  EXPECT_EQ(unit.lo.x, 0.0);
  EXPECT_EQ(unit.hi.z, 10.0);
}

TEST(BlueprintTopologies, TwoDimensionalUniformGridBecomesQuads) {
  Node root;
  root["coordsets/grid/type"] = "uniform";
  root["coordsets/grid/dims/i"] = 4;
  root["coordsets/grid/dims/j"] = 3;
  root["coordsets/grid/origin/x"] = 1.0;
  root["coordsets/grid/spacing/dx"] = 0.5;
  root["topologies/cells/type"] = "uniform";
  root["topologies/cells/coordset"] = "grid";
  root["fields/level/association"] = "element";
  root["fields/level/topology"] = "cells";
  root["fields/level/values"] = std::vector<double>{0, 1, 2, 3, 4, 5};
  const Published published = from_blueprint(root);
  ASSERT_EQ(published.copies.size(), 1u);
  EXPECT_THAT(published.copies[0],
              HasSubstr("coordsets/grid: a 2D uniform grid becomes explicit quads (12 points and 6 cells generated)"));
  EXPECT_EQ(cells_of(published).single_shape(), CellShape::Quad);
  EXPECT_EQ(published.mesh.point_count(), 12u);
  EXPECT_EQ(published.mesh.cell_count(), 6u);
  const Aabb box = published.mesh.bounds();
  EXPECT_EQ(box.lo.x, 1.0);
  EXPECT_EQ(box.hi.x, 2.5);
  EXPECT_EQ(box.hi.y, 2.0);
  EXPECT_EQ(box.hi.z, 0.0);
  // Cell 4 is (i, j) = (1, 1): points 5, 6, 10, 9, counter-clockwise.
  mesh::CellIds cell;
  mesh::visit_cells(published.mesh, [&](const auto& source) { source.get(4, cell); });
  EXPECT_EQ(std::vector<std::int64_t>(cell.ids.begin(), cell.ids.begin() + 4),
            (std::vector<std::int64_t>{5, 6, 10, 9}));
}

TEST(BlueprintTopologies, IcosahedralShellMatchesShellGrid) {
  const mesh::ShellGrid reference(2, 3, 0.55, 1.0);
  std::vector<double> temperature(reference.point_count(), 1.0);
  std::vector<float> viscosity(reference.cell_count(), 2.0f);
  Node root;
  root["state/cycle"] = 100;
  root["topologies/shell/type"] = "icosahedral_shell";
  root["topologies/shell/mt"] = 2;
  root["topologies/shell/nr"] = 3;
  root["topologies/shell/r_inner"] = 0.55;
  root["topologies/shell/r_outer"] = 1;
  root["fields/temperature/association"] = "vertex";
  root["fields/temperature/topology"] = "shell";
  root["fields/temperature/values"].set_external(temperature);
  root["fields/viscosity/association"] = "element";
  root["fields/viscosity/topology"] = "shell";
  root["fields/viscosity/values"].set_external(viscosity);
  const Published published = from_blueprint(root);
  EXPECT_TRUE(published.copies.empty());
  EXPECT_EQ(published.cycle, 100);
  const auto& shell = std::get<mesh::ShellGrid>(published.mesh.geometry());
  EXPECT_EQ(shell.mt(), 2);
  EXPECT_EQ(shell.nr(), 3);
  EXPECT_EQ(shell.r_outer(), 1.0);
  EXPECT_EQ(published.mesh.point_count(), reference.point_count());
  EXPECT_EQ(published.mesh.cell_count(), reference.cell_count());
  EXPECT_EQ(published.mesh.point_count(), (10u * 4 + 2) * 4);
  EXPECT_EQ(published.mesh.cell_count(), 20u * 4 * 3);
  EXPECT_EQ(base(published.mesh.fields().get("viscosity").data), viscosity.data());
  temperature[5] = -1;
  EXPECT_EQ(published.mesh.fields().get("temperature").data.as_double(5), -1.0);

  root["fields/viscosity/values"].set_external(viscosity.data(), viscosity.size() - 1);
  EXPECT_THAT(failure(root), HasSubstr("fields/viscosity/values: 239 values for 240 elements"));
}

TEST(BlueprintFields, VectorComponentsAreJoinedInPlace) {
  TwoTets solver;
  std::vector<double> u = {1, 2, 3, 4, 5}, v = {6, 7, 8, 9, 10}, w = {11, 12, 13, 14, 15};
  Node root = solver.describe();
  root["fields/velocity/association"] = "vertex";
  root["fields/velocity/topology"] = "mesh";
  root["fields/velocity/values/u"].set_external(u);
  root["fields/velocity/values/v"].set_external(v);
  root["fields/velocity/values/w"].set_external(w);
  // An array-of-structs vector: (x, y) pairs, 16 bytes apart.
  std::vector<double> pairs = {1, -1, 2, -2};
  root["fields/flux/association"] = "element";
  root["fields/flux/topology"] = "mesh";
  root["fields/flux/values/x"].set_external(pairs.data(), 2, 0, 2 * sizeof(double));
  root["fields/flux/values/y"].set_external(pairs.data(), 2, sizeof(double), 2 * sizeof(double));

  const Published published = from_blueprint(root);
  EXPECT_TRUE(published.copies.empty());
  const DataArray& velocity = published.mesh.fields().get("velocity").data;
  EXPECT_EQ(velocity.components(), 3);
  EXPECT_EQ(base(velocity, 0), u.data());
  EXPECT_EQ(base(velocity, 1), v.data());
  EXPECT_EQ(base(velocity, 2), w.data());
  v[4] = -10;
  EXPECT_EQ(velocity.as_double(4, 1), -10.0);
  const DataArray& flux = published.mesh.fields().get("flux").data;
  EXPECT_EQ(flux.components(), 2);
  EXPECT_TRUE(flux.view<double>().contiguous());
  EXPECT_EQ(flux.as_double(1, 1), -2.0);

  // Components of different types cannot share one view: copied, and said so.
  std::vector<float> w_float = {11, 12, 13, 14, 15};
  root["fields/velocity/values/w"].set_external(w_float);
  const Published copied = from_blueprint(root);
  ASSERT_EQ(copied.copies.size(), 1u);
  EXPECT_THAT(copied.copies[0], HasSubstr("fields/velocity/values: components differ in type or stride"));
  EXPECT_EQ(copied.mesh.fields().get("velocity").data.as_double(2, 2), 13.0);
  EXPECT_EQ(copied.mesh.fields().get("velocity").data.as_double(4, 1), -10.0);
}

TEST(BlueprintTopologies, SeveralTopologiesChooseByName) {
  TwoTets solver;
  Node root = solver.describe();
  root["topologies/shell/type"] = "icosahedral_shell";
  root["topologies/shell/mt"] = 1;
  root["topologies/shell/nr"] = 1;
  root["topologies/shell/r_inner"] = 0.5;
  root["topologies/shell/r_outer"] = 1.0;
  std::vector<double> on_shell(mesh::ShellGrid(1, 1, 0.5, 1.0).point_count(), 3.0);
  root["fields/on_shell/association"] = "vertex";
  root["fields/on_shell/topology"] = "shell";
  root["fields/on_shell/values"].set_external(on_shell);

  const Published first = from_blueprint(root);
  EXPECT_EQ(first.topology, "mesh");
  EXPECT_EQ(first.mesh.fields().size(), 2u);  // temperature, pressure; not on_shell
  const Published shell = from_blueprint(root, "shell");
  EXPECT_EQ(shell.mesh.kind_name(), "shell");
  EXPECT_EQ(shell.mesh.fields().size(), 1u);
  EXPECT_NE(shell.mesh.fields().find("on_shell"), nullptr);
  EXPECT_THAT(failure(root, "volume"), HasSubstr("topologies: no topology 'volume' (have: mesh, shell)"));
}

TEST(BlueprintJson, OwnedArraysKeepTheMeshAlive) {
  Published published;
  {
    const Node root = Node::parse_json(R"({
      "state": {"cycle": 2, "time": 1.5},
      "coordsets": {"coords": {"type": "explicit",
                               "values": {"x": [0, 1, 0], "y": [0, 0, 1]}}},
      "topologies": {"mesh": {"type": "unstructured", "coordset": "coords",
                              "elements": {"shape": "tri", "connectivity": [0, 1, 2]}}},
      "fields": {"h": {"association": "vertex", "topology": "mesh", "values": [0.5, 1, 2]}}
    })");
    std::string report;
    EXPECT_TRUE(verify_blueprint(root, report)) << report;
    EXPECT_THAT(report, HasSubstr("topology 'mesh': unstructured mesh, 3 points, 1 cells, 1 fields, 1 copy"));
    published = from_blueprint(root);
  }
  // JSON lists of integers are Int64 arrays: x and y are integer coordinates (copied).
  EXPECT_THAT(published.copies.at(0), HasSubstr("coordsets/coords/values: x, y are integers; copied to Float64"));
  EXPECT_EQ(published.cycle, 2);
  EXPECT_EQ(published.time, 1.5);
  EXPECT_EQ(cells_of(published).connectivity().dtype(), DType::Int64);
  EXPECT_EQ(published.mesh.bounds().hi.y, 1.0);
  EXPECT_EQ(published.mesh.fields().get("h").data.as_double(0), 0.5);
}

TEST(BlueprintJson, JoinedOwnedComponentsStayAlive) {
  Published published;
  {
    const Node root = Node::parse_json(R"({
      "coordsets": {"c": {"type": "explicit", "values": {"x": [0.0, 1.5, 0.0], "y": [0.0, 0.0, 2.5]}}},
      "topologies": {"t": {"type": "unstructured", "coordset": "c",
                           "elements": {"shape": "tri", "connectivity": [0, 1, 2]}}},
      "fields": {"wind": {"association": "element", "topology": "t", "values": {"u": [0.5], "v": [-0.5]}}}
    })");
    published = from_blueprint(root);
  }
  // x and y are the parsed lists themselves (z: zeros), and so are the wind's components.
  ASSERT_EQ(published.copies.size(), 1u);
  EXPECT_THAT(published.copies[0], HasSubstr("coordsets/c/values/z: missing (2D)"));
  EXPECT_TRUE(cells_of(published).points().owns_memory());
  EXPECT_EQ(published.mesh.bounds().hi.x, 1.5);
  EXPECT_EQ(published.mesh.bounds().hi.y, 2.5);
  const DataArray& wind = published.mesh.fields().get("wind").data;
  EXPECT_EQ(wind.components(), 2);
  EXPECT_EQ(wind.as_double(0, 1), -0.5);
}

TEST(BlueprintErrors, EveryMessageNamesThePath) {
  TwoTets solver;
  const Node good = solver.describe();
  std::string report;
  EXPECT_TRUE(verify_blueprint(good, report)) << report;
  EXPECT_THAT(report, HasSubstr("zero copy"));

  // Each case edits a copy of the good description.
  using Edit = std::function<void(Node&)>;
  std::vector<int> too_high = {0, 1, 2, 3, 1, 2, 3, 99};
  std::vector<double> reals(8, 0.0);
  std::vector<double> four(4, 0.0), one(1, 0.0);
  const std::vector<std::pair<Edit, std::string>> cases = {
      {[](Node& n) { n["topologies/mesh/elements/shape"] = "hexagon"; },
       "topologies/mesh/elements/shape: unknown shape 'hexagon' (known: point, line, tri, quad, tet, hex, wedge, "
       "pyramid, mixed)"},
      {[](Node& n) { n["topologies/mesh/elements/shape"] = "polyhedral"; },
       "topologies/mesh/elements/shape: shape 'polyhedral' is not supported yet"},
      {[](Node& n) { n["topologies/mesh/coordset"] = "nodes"; }, "topologies/mesh/coordset: no coordset 'nodes'"},
      {[](Node& n) { n.remove("coordsets"); }, "topologies/mesh/coordset: no coordset 'coords'"},
      {[](Node& n) { n.remove("topologies/mesh/coordset"); }, "topologies/mesh/coordset: missing"},
      {[](Node& n) { n.remove("topologies"); }, "topologies: missing"},
      {[](Node& n) { n["topologies/mesh/type"] = "rectilinear"; },
       "topologies/mesh/type: unknown topology type 'rectilinear' (known: unstructured, uniform, icosahedral_shell)"},
      {[](Node& n) { n["coordsets/coords/type"] = "rectilinear"; },
       "topologies/mesh/coordset: an unstructured topology needs an explicit coordset; 'coords' is rectilinear"},
      {[](Node& n) { n["topologies/mesh/type"] = "uniform"; },
       "topologies/mesh/coordset: a uniform topology needs a uniform coordset; 'coords' is explicit"},
      {[](Node& n) { n.remove("coordsets/coords/values/x"); }, "coordsets/coords/values/x: missing"},
      {[](Node& n) { n["coordsets/coords/values/y"] = "0 1 2"; },
       "coordsets/coords/values/y: expected an array, got string"},
      {[&](Node& n) { n["coordsets/coords/values/y"].set_external(four); },
       "coordsets/coords/values/y: 4 values, but x has 5"},
      {[&](Node& n) { n["topologies/mesh/elements/connectivity"].set_external(too_high); },
       "topologies/mesh: cell 1 refers to point 99, but there are 5 points"},
      {[&](Node& n) { n["topologies/mesh/elements/connectivity"].set_external(too_high.data(), 7); },
       "topologies/mesh/elements/connectivity: 7 ids are not a whole number of 4-vertex tets"},
      {[&](Node& n) { n["topologies/mesh/elements/connectivity"].set_external(reals); },
       "topologies/mesh/elements/connectivity: expected integers, got Float64"},
      {[&](Node& n) { n["fields/temperature/values"].set_external(four); },
       "fields/temperature/values: 4 values for 5 vertices"},
      {[&](Node& n) { n["fields/pressure/values"].set_external(one); },
       "fields/pressure/values: 1 values for 2 elements"},
      {[](Node& n) { n["fields/temperature/values"] = 3.0; },
       "fields/temperature/values: expected an array, or one array per component, got float64"},
      {[&](Node& n) {
         n.remove("fields/temperature/values");
         n["fields/temperature/values/u"].set_external(solver.temperature);
         n["fields/temperature/values/v"].set_external(four);
       },
       "fields/temperature/values/v: 4 values, but u has 5"},
      {[](Node& n) { n["fields/temperature/association"] = "face"; },
       "fields/temperature/association: unknown association 'face' (known: vertex, element)"},
      {[](Node& n) { n.remove("fields/temperature/association"); }, "fields/temperature/association: missing"},
      {[](Node& n) { n["fields/temperature/topology"] = "other"; }, "fields/temperature/topology: no topology 'other'"},
      {[](Node& n) { n["state/cycle"] = "seven"; }, "state/cycle: expected an integer, got string"},
      {[](Node& n) { n["state/time"] = "noon"; }, "state/time: expected a number, got string"},
  };
  for (const auto& [edit, expected] : cases) {
    SCOPED_TRACE(expected);
    Node root = good;
    edit(root);
    EXPECT_THAT(failure(root), HasSubstr(expected));
  }
}

TEST(BlueprintErrors, MixedMessagesNameThePath) {
  MixedCells solver;
  std::vector<std::int32_t> unknown_id = {4, 7, 2, 3};
  std::vector<std::int32_t> wrong_sizes = {5, 7, 6, 5};  // (the same total)
  std::vector<std::int32_t> unpacked = {0, 3, 12, 18};
  using Edit = std::function<void(Node&)>;
  const std::vector<std::pair<Edit, std::string>> cases = {
      {[&](Node& n) { n["topologies/mesh/elements/shapes"].set_external(unknown_id); },
       "topologies/mesh/elements/shapes: element 1 has shape id 7, which shape_map does not name"},
      {[](Node& n) { n["topologies/mesh/elements/shape_map/hexagon"] = 5; },
       "topologies/mesh/elements/shape_map/hexagon: unknown shape 'hexagon'"},
      {[](Node& n) { n["topologies/mesh/elements/shape_map/tet"] = "four"; },
       "topologies/mesh/elements/shape_map/tet: expected an integer, got string"},
      {[](Node& n) { n.remove("topologies/mesh/elements/shape_map"); }, "topologies/mesh/elements/shape_map: missing"},
      {[&](Node& n) { n["topologies/mesh/elements/sizes"].set_external(solver.sizes.data(), 3); },
       "topologies/mesh/elements/sizes: 3 values for 4 elements"},
      {[&](Node& n) { n["topologies/mesh/elements/offsets"].set_external(solver.offsets.data(), 2); },
       "topologies/mesh/elements/offsets: 2 values for 4 elements"},
      {[&](Node& n) { n["topologies/mesh/elements/sizes"].set_external(wrong_sizes); },
       "topologies/mesh/elements/offsets: element 1 starts at 4, but the sizes before it put it at 5"},
      {[&](Node& n) {
         n.remove("topologies/mesh/elements/offsets");
         n["topologies/mesh/elements/sizes"].set_external(wrong_sizes);
       },
       "topologies/mesh: cell 0 (tetra) has 5 vertices, expected 4"},
      {[&](Node& n) { n["topologies/mesh/elements/offsets"].set_external(unpacked); },
       "topologies/mesh/elements/offsets: element 1 starts at 3, but the sizes before it put it at 4"},
  };
  for (const auto& [edit, expected] : cases) {
    SCOPED_TRACE(expected);
    Node root = solver.describe(true);
    edit(root);
    EXPECT_THAT(failure(root), HasSubstr(expected));
  }
}

TEST(BlueprintErrors, StructuredMessagesNameThePath) {
  Node grid;
  grid["coordsets/grid/type"] = "uniform";
  grid["coordsets/grid/dims/i"] = 1;
  grid["coordsets/grid/dims/j"] = 3;
  grid["coordsets/grid/dims/k"] = 3;
  grid["topologies/cells/type"] = "uniform";
  grid["topologies/cells/coordset"] = "grid";
  EXPECT_THAT(failure(grid), HasSubstr("coordsets/grid: uniform grid: dimension 0 has 1 points (need at least 2)"));
  grid.remove("coordsets/grid/dims/k");
  EXPECT_THAT(failure(grid), HasSubstr("coordsets/grid: uniform grid: dimension 0 has 1 points"));
  grid["coordsets/grid/dims/k"] = 2.5;
  EXPECT_THAT(failure(grid), HasSubstr("coordsets/grid/dims/k: expected an integer, got 2.5"));

  Node shell;
  shell["topologies/shell/type"] = "icosahedral_shell";
  shell["topologies/shell/mt"] = 0;
  shell["topologies/shell/nr"] = 2;
  shell["topologies/shell/r_inner"] = 0.5;
  shell["topologies/shell/r_outer"] = 1.0;
  EXPECT_THAT(failure(shell), HasSubstr("topologies/shell: shell grid: mt = 0 (must be 1 to 4096)"));
  shell["topologies/shell/mt"] = 2;
  shell["topologies/shell/r_outer"] = 0.25;
  EXPECT_THAT(failure(shell), HasSubstr("topologies/shell: shell grid: radii 0.5 and 0.25"));
  shell.remove("topologies/shell/nr");
  EXPECT_THAT(failure(shell), HasSubstr("topologies/shell/nr: missing"));
  shell["topologies/shell/nr"] = std::int64_t{1} << 40;
  EXPECT_THAT(failure(shell), HasSubstr("topologies/shell/nr: 1099511627776 is out of range"));
}

}  // namespace blueprint_test
}  // namespace strata::insitu
