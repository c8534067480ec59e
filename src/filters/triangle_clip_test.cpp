// The one-pass triangle clip against the general plane-by-plane path (plane_split.hpp) on
// the same surfaces: the same area and field integrals, every open edge on a plane, and the
// same result whatever the thread count.
#include "filters/triangle_clip.hpp"

#include <map>

#include <gtest/gtest.h>

#include "filters/boundary.hpp"
#include "filters/clip.hpp"
#include "filters/test_surface_facts.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace triangle_clip_test {

/// The closed boundary of a jittered tetrahedral box, with a point field x + 2y and a cell field.
Mesh closed_surface() {
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Tet;
  o.n = 7;
  o.jitter = 0.2;
  Mesh surface = boundary(mesh::generate_box(o), {.normals = false});
  surface.add_field(
      {"f", mesh::Association::Point, mesh::sample_points(surface, [](const Vec3d& p) { return p.x + 2 * p.y; })});
  std::vector<std::int32_t> id(surface.cell_count());
  for (std::size_t c = 0; c < id.size(); ++c) id[c] = static_cast<std::int32_t>(c % 5);
  surface.add_field({"id", mesh::Association::Cell, DataArray::owned(std::move(id))});
  return surface;
}

/// The same triangles in the mixed-cell layout, which takes the general path.
Mesh as_mixed(const Mesh& surface) {
  const auto& u = std::get<mesh::UnstructuredMesh>(surface.geometry());
  const std::size_t n = u.cell_count();
  std::vector<std::uint8_t> shapes(n, static_cast<std::uint8_t>(mesh::CellShape::Triangle));
  std::vector<std::int32_t> offsets(n + 1);
  for (std::size_t c = 0; c <= n; ++c) offsets[c] = static_cast<std::int32_t>(3 * c);
  Mesh mixed(mesh::UnstructuredMesh(u.points(), DataArray::owned(std::move(shapes)), DataArray::owned(std::move(offsets)),
                                    u.connectivity()));
  for (const auto& f : surface.fields().all()) mixed.add_field(f);
  return mixed;
}

struct Integrals {
  double area = 0, f = 0, id = 0;
};

/// Area and the area integrals of the point field f (linear) and cell field id.
Integrals integrals(const Mesh& m) {
  const auto& u = std::get<mesh::UnstructuredMesh>(m.geometry());
  const auto conn = u.connectivity().view<std::int32_t>();
  const auto& f = m.fields().get("f").data;
  const auto& id = m.fields().get("id").data;
  Integrals s;
  for (std::size_t t = 0; t < u.cell_count(); ++t) {
    Vec3d p[3];
    double fv = 0;
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(conn(3 * t + k));
      p[k] = {u.points().as_double(v, 0), u.points().as_double(v, 1), u.points().as_double(v, 2)};
      fv += f.as_double(v) / 3;
    }
    const double a = 0.5 * length(cross(p[1] - p[0], p[2] - p[0]));
    s.area += a;
    s.f += a * fv;
    s.id += a * id.as_double(t);
  }
  return s;
}

/// Edges used by one triangle only, each with its largest distance to the nearest plane.
double worst_open_edge(const Mesh& m, const std::vector<Plane>& planes) {
  const auto& u = std::get<mesh::UnstructuredMesh>(m.geometry());
  const auto conn = u.connectivity().view<std::int32_t>();
  std::map<std::pair<int, int>, int> uses;
  for (std::size_t t = 0; t < u.cell_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = conn(3 * t + k), b = conn(3 * t + (k + 1) % 3);
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  double worst = 0;
  for (const auto& [edge, count] : uses) {
    if (count != 1) continue;
    double edge_worst = 0;
    for (int v : {edge.first, edge.second}) {
      const Vec3d p{u.points().as_double(static_cast<std::size_t>(v), 0), u.points().as_double(static_cast<std::size_t>(v), 1),
                    u.points().as_double(static_cast<std::size_t>(v), 2)};
      double nearest = HUGE_VAL;
      for (const Plane& plane : planes) nearest = std::min(nearest, std::abs(plane.distance(p)));
      edge_worst = std::max(edge_worst, nearest);
    }
    worst = std::max(worst, edge_worst);
  }
  return worst;
}

struct PlaneCase {
  std::vector<Plane> planes;
  bool inside_out;
};

class TriangleClip : public ::testing::TestWithParam<PlaneCase> {};

TEST_P(TriangleClip, AgreesWithTheGeneralPathAndOpensOnlyOnThePlanes) {
  const Mesh surface = closed_surface();
  ASSERT_TRUE(is_triangle_surface(surface));
  std::vector<Plane> unit;
  for (const Plane& p : GetParam().planes) unit.push_back(p.unit());
  const Mesh fast = clip_triangles(surface, unit, GetParam().inside_out);
  ClipOptions o;
  o.planes = GetParam().planes;
  o.inside_out = GetParam().inside_out;
  const Mesh general = clip_cells(as_mixed(surface), o);
  const Integrals a = integrals(fast), b = integrals(general);
  EXPECT_GT(a.area, 0.5);
  EXPECT_NEAR(a.area, b.area, 1e-6);
  EXPECT_NEAR(a.f, b.f, 1e-6);
  EXPECT_NEAR(a.id, b.id, 1e-6);
  EXPECT_LT(worst_open_edge(fast, unit), 1e-6) << "an edge off every plane is open: the clip is not watertight";
  EXPECT_EQ(facts(fast).area, facts(fast).area);  // (facts() accepts the output)
}

INSTANTIATE_TEST_SUITE_P(
    Planes, TriangleClip,
    ::testing::Values(PlaneCase{{{{0.37, 0, 0}, {1, 0, 0}}}, false}, PlaneCase{{{{0.37, 0, 0}, {1, 0, 0}}}, true},
                      PlaneCase{{{{0.4, 0, 0}, {1, 0, 0}}, {{0, 0.6, 0}, {0, -2, 0}}}, false},
                      PlaneCase{{{{0.4, 0, 0}, {1, 0, 0}}, {{0, 0.6, 0}, {0, -2, 0}}}, true},
                      PlaneCase{{{{0.5, 0.5, 0.5}, {1, 0, 0}}, {{0.5, 0.5, 0.5}, {0, 1, 0}}, {{0.5, 0.5, 0.5}, {0, 0, 1}}},
                                true},
                      PlaneCase{{{{0.3, 0.3, 0.3}, {1, 1, 0}}, {{0.6, 0.6, 0.6}, {-1, 0, 1}}, {{0.5, 0.5, 0.5}, {0, 1, 1}}},
                                false}));

TEST(TriangleClipPath, ClipUsesItForTriangleSurfacesAndTheThreadCountChangesNothing) {
  const Mesh surface = closed_surface();
  ClipOptions o;
  o.planes = {{{0.4, 0, 0}, {1, 0, 0}}, {{0, 0.6, 0}, {0, 1, 0}}};
  o.inside_out = true;
  const Mesh parallel = clip(surface, o);
  Mesh serial;
  {
    ThreadLimit one(1);
    serial = clip(surface, o);
  }
  const auto& a = std::get<mesh::UnstructuredMesh>(parallel.geometry());
  const auto& b = std::get<mesh::UnstructuredMesh>(serial.geometry());
  EXPECT_EQ(a.connectivity().to_vector<int>(), b.connectivity().to_vector<int>());
  EXPECT_EQ(a.points().to_vector<float>(), b.points().to_vector<float>());
  EXPECT_NE(parallel.fields().find("Normals"), nullptr);
}

TEST(TriangleClipPath, APlaneThroughPointsMakesNoSlivers) {
  // A flat grid of unit squares split into triangles, cut along a grid line at x = 2.
  std::vector<float> xyz;
  std::vector<std::int32_t> conn;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 4; ++i) xyz.insert(xyz.end(), {float(i), float(j), 0});
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const int p = j * 5 + i;
      conn.insert(conn.end(), {p, p + 1, p + 6, p, p + 6, p + 5});
    }
  const Mesh grid(mesh::UnstructuredMesh(DataArray::owned(xyz, 3), mesh::CellShape::Triangle, DataArray::owned(conn)));
  const Mesh kept = clip_triangles(grid, {Plane{{2, 0, 0}, {1, 0, 0}}}, false);
  EXPECT_EQ(kept.cell_count(), 12u);  // the right half's triangles, none cut
  EXPECT_EQ(kept.point_count(), 12u);
  EXPECT_NEAR(facts(kept).area, 6.0, 1e-9);
}

}  // namespace triangle_clip_test
}  // namespace strata::filters
