// The quality metrics against VTK's vtkMeshQuality (python3-vtk9), cell by cell: the mesh
// goes to VTK as a .vtu file and tests/interop/quality_vtk.py sends VTK's numbers back.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>

#include "filters/cell_quality.hpp"
#include "io/vtu_writer.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace quality_vtk_test {

using mesh::Mesh;

struct VtkRow {
  int type = 0;
  double scaled_jacobian = 0, edge_ratio = 0, size = 0, min_angle = 0;
};

std::vector<VtkRow> read_rows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<VtkRow> rows;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::string sj, er, size, angle;  // as text: Python writes "nan" and "inf"
    VtkRow row;
    fields >> row.type >> sj >> er >> size >> angle;
    row.scaled_jacobian = std::stod(sj), row.edge_ratio = std::stod(er), row.size = std::stod(size);
    row.min_angle = std::stod(angle);
    rows.push_back(row);
  }
  return rows;
}

// VTK's numbers for every cell of `mesh`, or nothing when VTK is not installed.
std::optional<std::vector<VtkRow>> vtk_quality(const Mesh& mesh, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("strata_quality_{}_{}", getpid(), name);
  std::filesystem::create_directories(dir);
  const auto vtu = dir / "mesh.vtu", csv = dir / "quality.csv";
  io::write_vtu(mesh, vtu.string());
  const std::string command = fmt::format("/usr/bin/python3 '{}/tests/interop/quality_vtk.py' '{}' '{}'",
                                          STRATA_SOURCE_DIR, vtu.string(), csv.string());
  const int status = std::system(command.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::optional<std::vector<VtkRow>> rows;
  if (code == 0) rows = read_rows(csv);
  std::filesystem::remove_all(dir);
  if (code != 77 && code != 127) {
    EXPECT_EQ(code, 0) << command;
  }
  return rows;
}

bool close(double a, double b) {
  return (std::isinf(a) && std::isinf(b)) || std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

// Where VTK 9.1's Verdict differs from the textbook definitions strata follows, the test
// recomputes VTK's numbers the way Verdict does, to show that the difference is that and
// nothing else:
//  - tetrahedron minimum angle: the angles between four face normals that are not all
//    outward, so for some edges it takes 180 - dihedral;
//  - hexahedron edge ratio: the longest of the first six edges over the shortest of all
//    twelve (a slip in hex_edge_ratio);
//  - hexahedron volume: the Jacobian determinant at the centre (exact for parallelepipeds;
//    strata's is exact for any trilinear hexahedron, so that cells sum to the box).
double verdict_tet_min_angle(std::span<const Vec3d> p) {
  const Vec3d ab = p[1] - p[0], ad = p[3] - p[0], bc = p[2] - p[1], cd = p[3] - p[2];
  const Vec3d n[4] = {cross(ab, bc), cross(ab, ad), cross(ad, cd), cross(bc, cd)};
  double m = INFINITY;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) m = std::min(m, std::acos(dot(n[i], n[j]) / (length(n[i]) * length(n[j]))));
  return m * 180 / std::numbers::pi;
}

double textbook_tet_min_dihedral(std::span<const Vec3d> p) {
  double m = INFINITY;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      int o[2], k = 0;
      for (int v = 0; v < 4; ++v)
        if (v != a && v != b) o[k++] = v;
      const Vec3d e = normalize(p[b] - p[a]);
      Vec3d u = p[o[0]] - p[a], w = p[o[1]] - p[a];
      u -= e * dot(u, e);
      w -= e * dot(w, e);
      m = std::min(m, std::acos(dot(u, w) / (length(u) * length(w))));
    }
  return m * 180 / std::numbers::pi;
}

double verdict_hex_edge_ratio(mesh::CellShape shape, std::span<const Vec3d> p) {
  const auto& edges = mesh::shape_info(shape).edges;
  double first_six = 0, shortest = INFINITY;
  for (int e = 0; e < 12; ++e) {
    const double l = length(p[edges[e][1]] - p[edges[e][0]]);
    if (e < 6) first_six = std::max(first_six, l);
    shortest = std::min(shortest, l);
  }
  return first_six / shortest;
}

double verdict_hex_volume(std::span<const Vec3d> p) {
  const Vec3d x = (p[1] + p[2] + p[5] + p[6]) - (p[0] + p[3] + p[4] + p[7]);
  const Vec3d y = (p[2] + p[3] + p[6] + p[7]) - (p[0] + p[1] + p[4] + p[5]);
  const Vec3d z = (p[4] + p[5] + p[6] + p[7]) - (p[0] + p[1] + p[2] + p[3]);
  return dot(x, cross(y, z)) / 64;
}

// How many cells of a shape were compared, and how many agree with VTK on each metric.
struct Agreement {
  std::size_t cells = 0, scaled_jacobian = 0, edge_ratio = 0, size = 0, min_angle = 0;
};

// Compares every tetrahedron, hexahedron, triangle and quadrilateral (VTK 9.1 has no
// measures for the other shapes), checking VTK's deviations against their replicas.
std::map<mesh::CellShape, Agreement> compare(const Mesh& mesh, const std::vector<VtkRow>& vtk) {
  EXPECT_EQ(vtk.size(), mesh.cell_count());
  std::map<mesh::CellShape, Agreement> out;
  mesh::for_each_cell(
      mesh,
      [&](std::size_t c, const mesh::Cell& cell) {
        using S = mesh::CellShape;
        if (cell.shape != S::Tetra && cell.shape != S::Hexahedron && cell.shape != S::Triangle && cell.shape != S::Quad)
          return;
        const VtkRow& row = vtk[c];
        const auto p = cell.coordinates();
        EXPECT_EQ(row.type, static_cast<int>(cell.shape));
        const CellQuality q = cell_quality(cell.shape, p);
        Agreement& a = out[cell.shape];
        ++a.cells;
        a.scaled_jacobian += close(q.scaled_jacobian, row.scaled_jacobian);
        a.edge_ratio += close(q.aspect_ratio, row.edge_ratio);
        a.size += close(q.volume, row.size);
        a.min_angle += close(q.min_dihedral_angle, row.min_angle);
        if (cell.shape == S::Tetra) {
          EXPECT_NEAR(q.min_dihedral_angle, textbook_tet_min_dihedral(p), 1e-9) << "cell " << c;
          EXPECT_NEAR(row.min_angle, verdict_tet_min_angle(p), 1e-6) << "cell " << c;  // VTK rounds it to float
        }
        if (cell.shape == S::Hexahedron) {
          EXPECT_NEAR(row.edge_ratio, verdict_hex_edge_ratio(cell.shape, p), 1e-9) << "cell " << c;
          EXPECT_NEAR(row.size, verdict_hex_volume(p), 1e-12) << "cell " << c;
        }
      },
      std::numeric_limits<std::size_t>::max());
  return out;
}

Mesh box(mesh::BoxShape shape, double jitter) {
  mesh::BoxOptions o;
  o.shape = shape;
  o.n = 6;
  o.jitter = jitter;
  return mesh::generate_box(o);
}

class QualityAgainstVtk : public ::testing::TestWithParam<std::pair<mesh::BoxShape, double>> {};

TEST_P(QualityAgainstVtk, VolumeCellsAgreeCellByCell) {
  const Mesh input = box(GetParam().first, GetParam().second);
  const auto vtk = vtk_quality(input, "box");
  if (!vtk) GTEST_SKIP() << "VTK (python3-vtk9) is not installed";
  const auto agreement = compare(input, *vtk);
  ASSERT_FALSE(agreement.empty());
  for (const auto& [shape, a] : agreement) {
    SCOPED_TRACE(std::string(mesh::shape_info(shape).name));
    EXPECT_EQ(a.scaled_jacobian, a.cells);
    if (shape == mesh::CellShape::Tetra) {
      EXPECT_EQ(a.edge_ratio, a.cells);
      EXPECT_EQ(a.size, a.cells);
      EXPECT_GT(a.min_angle, a.cells / 2);  // the rest: VTK's supplementary angles
    } else {
      EXPECT_GT(a.edge_ratio, 0u);  // the rest: VTK's six-edge maximum
    }
    std::printf("  %-10s %5zu cells: VTK agrees on scaled Jacobian %zu, edge ratio %zu, volume %zu, min angle %zu\n",
                std::string(mesh::shape_info(shape).name).c_str(), a.cells, a.scaled_jacobian, a.edge_ratio, a.size,
                a.min_angle);
  }
}

// Mixed (hexahedra, tetrahedra, pyramids, prisms) with moderate jitter; tetrahedra and
// hexahedra with strong jitter, so that some corners fold over (negative Jacobians).
INSTANTIATE_TEST_SUITE_P(Boxes, QualityAgainstVtk,
                         ::testing::Values(std::pair{mesh::BoxShape::Mixed, 0.3}, std::pair{mesh::BoxShape::Tet, 0.45},
                                           std::pair{mesh::BoxShape::Hex, 0.45}));

class QualityAgainstVtkSurface : public ::testing::TestWithParam<double> {};

TEST_P(QualityAgainstVtkSurface, TrianglesAndQuadrilateralsAgreeCellByCell) {
  // A jittered grid, flat or bumpy: quadrilaterals in even columns, triangle pairs in odd.
  const int n = 8;
  const double bump = GetParam();
  std::vector<double> xyz;
  auto wobble = [&](int i, int j, int axis) {
    return (axis < 2 ? 0.3 : bump) * std::sin(1.7 * i + 2.3 * j + 0.9 * axis);
  };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) xyz.insert(xyz.end(), {i + wobble(i, j, 0), j + wobble(i, j, 1), wobble(i, j, 2)});
  std::vector<std::uint8_t> shapes;
  std::vector<std::int32_t> offsets{0}, conn;
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::int32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (i % 2 == 0) {
        shapes.push_back(9);
        conn.insert(conn.end(), {a, b, c, d});
      } else {
        shapes.insert(shapes.end(), {5, 5});
        conn.insert(conn.end(), {a, b, c, a, c, d});
        offsets.push_back(static_cast<std::int32_t>(conn.size() - 3));
      }
      offsets.push_back(static_cast<std::int32_t>(conn.size()));
    }
  const Mesh surface(mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), DataArray::owned(std::move(shapes)),
                                            DataArray::owned(std::move(offsets)), DataArray::owned(std::move(conn))));
  const auto vtk = vtk_quality(surface, "surface");
  if (!vtk) GTEST_SKIP() << "VTK (python3-vtk9) is not installed";
  const auto agreement = compare(surface, *vtk);
  ASSERT_EQ(agreement.size(), 2u);
  for (const auto& [shape, a] : agreement) {
    SCOPED_TRACE(std::string(mesh::shape_info(shape).name));
    EXPECT_EQ(a.scaled_jacobian, a.cells);
    EXPECT_EQ(a.edge_ratio, a.cells);
    EXPECT_EQ(a.min_angle, a.cells);
    // A quadrilateral that is not flat has no one area: VTK projects its corners onto the
    // normal at the centre, strata adds the four triangles around the centre.
    if (shape == mesh::CellShape::Triangle || bump == 0) {
      EXPECT_EQ(a.size, a.cells);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(FlatAndBumpy, QualityAgainstVtkSurface, ::testing::Values(0.0, 0.3));

}  // namespace quality_vtk_test
}  // namespace strata::filters
