#include "filters/quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "filters/cell_quality.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace quality_test {

using mesh::CellShape;
using mesh::Mesh;

const double kRegularDihedral = std::acos(1.0 / 3) * 180 / std::numbers::pi;  // 70.53 degrees

CellQuality of(CellShape shape, std::vector<Vec3d> p) {
  EXPECT_EQ(p.size(), static_cast<std::size_t>(mesh::vertex_count(shape)));
  return cell_quality(shape, p);
}

TEST(CellQuality, RegularTetrahedron) {
  const CellQuality q = of(CellShape::Tetra, {{1, 1, 1}, {-1, 1, -1}, {1, -1, -1}, {-1, -1, 1}});
  EXPECT_NEAR(q.volume, 8.0 / 3, 1e-12);
  EXPECT_NEAR(q.aspect_ratio, 1, 1e-12);
  EXPECT_NEAR(q.scaled_jacobian, 1, 1e-12);
  EXPECT_NEAR(q.min_dihedral_angle, kRegularDihedral, 1e-9);
  const CellQuality inverted = of(CellShape::Tetra, {{-1, 1, -1}, {1, 1, 1}, {1, -1, -1}, {-1, -1, 1}});
  EXPECT_NEAR(inverted.scaled_jacobian, -1, 1e-12);
  EXPECT_NEAR(inverted.volume, -8.0 / 3, 1e-12);
  EXPECT_NEAR(of(CellShape::Tetra, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}).scaled_jacobian, 0, 1e-12);
}

TEST(CellQuality, IdealShapesScoreOne) {
  const auto& hex = mesh::shape_info(CellShape::Hexahedron).parametric;  // the unit cube
  const CellQuality cube = cell_quality(CellShape::Hexahedron, {hex.data(), 8});
  EXPECT_NEAR(cube.volume, 1, 1e-12);
  EXPECT_NEAR(cube.aspect_ratio, 1, 1e-12);
  EXPECT_NEAR(cube.scaled_jacobian, 1, 1e-12);
  EXPECT_NEAR(cube.min_dihedral_angle, 90, 1e-9);

  const double h = std::sqrt(3.0) / 2;  // equilateral triangles, unit height; VTK's wedge
  // has its first triangle clockwise seen from the second
  const CellQuality wedge =
      of(CellShape::Wedge, {{0, 0, 0}, {0.5, h, 0}, {1, 0, 0}, {0, 0, 1}, {0.5, h, 1}, {1, 0, 1}});
  EXPECT_NEAR(wedge.scaled_jacobian, 1, 1e-12);
  EXPECT_NEAR(wedge.aspect_ratio, 1, 1e-12);
  EXPECT_NEAR(wedge.min_dihedral_angle, 60, 1e-9);
  EXPECT_NEAR(wedge.volume, h / 2, 1e-12);

  const CellQuality pyramid =
      of(CellShape::Pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, std::sqrt(0.5)}});
  EXPECT_NEAR(pyramid.scaled_jacobian, 1, 1e-12);
  EXPECT_NEAR(pyramid.aspect_ratio, 1, 1e-12);
  EXPECT_NEAR(pyramid.volume, std::sqrt(0.5) / 3, 1e-12);

  const auto& octa = mesh::shape_info(CellShape::Octahedron).parametric;
  const CellQuality octahedron = cell_quality(CellShape::Octahedron, {octa.data(), 6});
  EXPECT_NEAR(octahedron.scaled_jacobian, 1, 1e-12);
  EXPECT_NEAR(octahedron.volume, 4.0 / 3, 1e-12);
  EXPECT_NEAR(octahedron.min_dihedral_angle, 180 - kRegularDihedral, 1e-9);  // 109.47 degrees

  const CellQuality triangle = of(CellShape::Triangle, {{0, 0, 0}, {1, 0, 0}, {0.5, h, 0}});
  EXPECT_NEAR(triangle.scaled_jacobian, 1, 1e-12);
  EXPECT_NEAR(triangle.min_dihedral_angle, 60, 1e-9);
  const CellQuality square = of(CellShape::Quad, {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});
  EXPECT_NEAR(square.scaled_jacobian, 1, 1e-12);
  EXPECT_NEAR(square.volume, 4, 1e-12);
  EXPECT_NEAR(square.min_dihedral_angle, 90, 1e-9);
}

TEST(CellQuality, ShearedAndInvertedCells) {
  // A cube whose top is shifted by 1 in x: corners at 45 degrees.
  const CellQuality sheared = of(
      CellShape::Hexahedron, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 1}, {2, 0, 1}, {2, 1, 1}, {1, 1, 1}});
  EXPECT_NEAR(sheared.scaled_jacobian, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(sheared.volume, 1, 1e-12);
  EXPECT_NEAR(sheared.aspect_ratio, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(sheared.min_dihedral_angle, 45, 1e-9);
  // Top and bottom swapped: inside out.
  const CellQuality inverted = of(
      CellShape::Hexahedron, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  EXPECT_NEAR(inverted.scaled_jacobian, -1, 1e-12);
  EXPECT_LT(inverted.volume, 0);
  // One corner pushed through the opposite face: locally inverted, volume still positive.
  const CellQuality dented =
      of(CellShape::Hexahedron,
         {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0.8, 0.8, -0.2}});
  EXPECT_LT(dented.scaled_jacobian, 0);
  const CellQuality dart = of(CellShape::Quad, {{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}});  // reflex corner
  EXPECT_LT(dart.scaled_jacobian, 0);
  const CellQuality pyramid = of(CellShape::Pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, -1}});
  EXPECT_LT(pyramid.scaled_jacobian, 0);
  EXPECT_TRUE(std::isnan(of(CellShape::Vertex, {{0, 0, 0}}).aspect_ratio));
}

TEST(Quality, FieldsOnAZeroCopyOfTheInputAndHistograms) {
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Mixed;
  o.n = 6;
  o.jitter = 0.2;
  const Mesh input = mesh::generate_box(o);
  const QualityResult result = quality(input, {.metrics = {}, .bins = 10});
  ASSERT_EQ(result.metrics.size(), 4u);
  const auto& in = std::get<mesh::UnstructuredMesh>(input.geometry());
  const auto& out = std::get<mesh::UnstructuredMesh>(result.mesh.geometry());
  EXPECT_EQ(in.points().layout().base[0], out.points().layout().base[0]);  // shared, not copied
  EXPECT_EQ(in.connectivity().layout().base[0], out.connectivity().layout().base[0]);
  for (const MetricSummary& m : result.metrics) {
    const mesh::Field* field = result.mesh.fields().find(m.name, mesh::Association::Cell);
    ASSERT_NE(field, nullptr) << m.name;
    EXPECT_EQ(field->data.dtype(), DType::Float64);
    EXPECT_EQ(m.cells, input.cell_count()) << m.name;
    std::size_t total = 0;
    for (std::size_t c : m.histogram.counts) total += c;
    EXPECT_EQ(total, input.cell_count());
    EXPECT_EQ(m.histogram.counts.size(), 10u);
    EXPECT_EQ(m.histogram.lo, m.min);
    EXPECT_EQ(m.histogram.hi, m.max);
  }
  EXPECT_NEAR(result.metrics[0].mean * static_cast<double>(input.cell_count()), 1.0, 1e-5);  // volumes fill the box
  EXPECT_GT(result.metrics[2].min, 0);                                                       // jittered but valid
  EXPECT_LE(result.metrics[2].max, 1 + 1e-12);
}

TEST(Quality, GridsAreIdealAndShellsValid) {
  const Mesh grid(mesh::UniformGrid({0, 0, 0}, {0.5, 0.5, 0.5}, {4, 4, 4}));
  const QualityResult g = quality(grid, {.metrics = {"scaled_jacobian", "volume"}});
  ASSERT_EQ(g.metrics.size(), 2u);
  EXPECT_NEAR(g.metrics[0].min, 1, 1e-12);
  EXPECT_NEAR(g.metrics[1].max, 0.125, 1e-12);
  const QualityResult s = quality(mesh::generate_shell(4, 2));
  EXPECT_GT(s.metrics[2].min, 0.5);
}

TEST(Quality, Histogram) {
  const std::vector<double> values = {0, 1, 2, 3, 4, std::nan(""), INFINITY};
  const Histogram h = histogram(values, 4);
  EXPECT_EQ(h.lo, 0);
  EXPECT_EQ(h.hi, 4);
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{1, 1, 1, 2}));
  EXPECT_EQ(histogram(std::vector<double>{2, 2}, 3).counts, (std::vector<std::size_t>{2, 0, 0}));
  EXPECT_THROW(histogram(values, 0), Error);
}

TEST(Quality, BadInput) {
  const Mesh grid(mesh::UniformGrid({0, 0, 0}, {1, 1, 1}, {2, 2, 2}));
  try {
    quality(grid, {.metrics = {"skew"}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scaled_jacobian"), std::string::npos) << e.what();
  }
  EXPECT_THROW(quality(grid, {.metrics = {}, .bins = 0}), Error);
}

}  // namespace quality_test
}  // namespace strata::filters
