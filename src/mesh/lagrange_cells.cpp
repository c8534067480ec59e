#include "mesh/lagrange_cells.hpp"

#include <cmath>

#include <fmt/format.h>

namespace strata::mesh {
// (a named namespace: unity builds join this layer's files, whose anonymous ones are one)
namespace lagrange_cells_detail {
namespace {

using Lattice = std::vector<LatticePoint>;
using SubGrid = std::vector<std::pair<CellShape, std::vector<LatticePoint>>>;

std::string_view lagrange_name(std::uint8_t vtk_type) {
  switch (vtk_type) {
    case kVtkLagrangeCurve: return "Lagrange curve";
    case kVtkLagrangeTriangle: return "Lagrange triangle";
    case kVtkLagrangeQuadrilateral: return "Lagrange quadrilateral";
    case kVtkLagrangeTetra: return "Lagrange tetra";
    case kVtkLagrangeHexahedron: return "Lagrange hexahedron";
    default: return "Lagrange wedge";
  }
}

// The points of an order-n triangle's lattice in VTK's order (vertices, edges 0-1, 1-2,
// 2-0, then the interior as a triangle of order n - 3), shifted by (at, at).
void triangle_points(int n, int at, std::vector<std::array<int, 2>>& out) {
  if (n < 0) return;
  if (n == 0) {
    out.push_back({at, at});
    return;
  }
  const std::size_t first = out.size();
  out.insert(out.end(), {{0, 0}, {n, 0}, {0, n}});
  for (int i = 1; i < n; ++i) out.push_back({i, 0});
  for (int i = 1; i < n; ++i) out.push_back({n - i, i});
  for (int i = 1; i < n; ++i) out.push_back({0, n - i});
  for (std::size_t k = first; k < out.size(); ++k) out[k][0] += at, out[k][1] += at;
  triangle_points(n - 3, at + 1, out);
}

// An order-n tetrahedron's lattice (see the header), shifted by (at, at, at).
void tetra_points(int n, int at, Lattice& out) {
  if (n < 0) return;
  if (n == 0) {
    out.push_back({at, at, at});
    return;
  }
  const std::array<LatticePoint, 4> v = {{{0, 0, 0}, {n, 0, 0}, {0, n, 0}, {0, 0, n}}};
  // The lattice point of barycentric weights (in lattice units, summing to n) on vertices.
  auto mix = [&](std::initializer_list<std::pair<int, int>> terms) {
    LatticePoint p{at, at, at};
    for (auto [vertex, weight] : terms)
      for (int d = 0; d < 3; ++d) p[d] += v[static_cast<std::size_t>(vertex)][d] * weight / n;
    return p;
  };
  for (const LatticePoint& p : v) out.push_back({p[0] + at, p[1] + at, p[2] + at});
  constexpr std::array<std::array<int, 2>, 6> kEdges = {{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};
  for (const auto& [a, b] : kEdges)
    for (int t = 1; t < n; ++t) out.push_back(mix({{a, n - t}, {b, t}}));
  constexpr std::array<std::array<int, 3>, 4> kFaces = {{{0, 1, 3}, {2, 3, 1}, {0, 3, 2}, {0, 2, 1}}};
  std::vector<std::array<int, 2>> face;
  triangle_points(n - 3, 1, face);
  for (const auto& [a, b, c] : kFaces)
    for (const auto& [i, j] : face) out.push_back(mix({{a, n - i - j}, {b, i}, {c, j}}));
  tetra_points(n - 4, at + 1, out);
}

Lattice quad_points(int p, int q, int k) {
  Lattice out = {{0, 0, k}, {p, 0, k}, {p, q, k}, {0, q, k}};
  for (int i = 1; i < p; ++i) out.push_back({i, 0, k});
  for (int j = 1; j < q; ++j) out.push_back({p, j, k});
  for (int i = 1; i < p; ++i) out.push_back({i, q, k});
  for (int j = 1; j < q; ++j) out.push_back({0, j, k});
  return out;
}

Lattice hexahedron_points(int p, int q, int r) {
  Lattice out;
  for (int k : {0, r})
    for (int v = 0; v < 4; ++v) out.push_back(quad_points(p, q, k)[static_cast<std::size_t>(v)]);
  for (int k : {0, r}) {
    const Lattice ring = quad_points(p, q, k);
    out.insert(out.end(), ring.begin() + 4, ring.end());
  }
  for (const auto& [i, j] : std::array<std::array<int, 2>, 4>{{{0, 0}, {p, 0}, {p, q}, {0, q}}})
    for (int k = 1; k < r; ++k) out.push_back({i, j, k});
  for (int i : {0, p})
    for (int k = 1; k < r; ++k)
      for (int j = 1; j < q; ++j) out.push_back({i, j, k});
  for (int j : {0, q})
    for (int k = 1; k < r; ++k)
      for (int i = 1; i < p; ++i) out.push_back({i, j, k});
  for (int k : {0, r})
    for (int j = 1; j < q; ++j)
      for (int i = 1; i < p; ++i) out.push_back({i, j, k});
  for (int k = 1; k < r; ++k)
    for (int j = 1; j < q; ++j)
      for (int i = 1; i < p; ++i) out.push_back({i, j, k});
  return out;
}

Lattice wedge_points(int n, int r) {
  Lattice out;
  for (int k : {0, r}) out.insert(out.end(), {{0, 0, k}, {n, 0, k}, {0, n, k}});
  for (int k : {0, r}) {
    for (int i = 1; i < n; ++i) out.push_back({i, 0, k});
    for (int j = 1; j < n; ++j) out.push_back({n - j, j, k});
    for (int j = 1; j < n; ++j) out.push_back({0, n - j, k});
  }
  for (const auto& [i, j] : std::array<std::array<int, 2>, 3>{{{0, 0}, {n, 0}, {0, n}}})
    for (int k = 1; k < r; ++k) out.push_back({i, j, k});
  auto triangle_rows = [&](int k) {
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n - j; ++i) out.push_back({i, j, k});
  };
  for (int k : {0, r}) triangle_rows(k);
  for (int k = 1; k < r; ++k)
    for (int i = 1; i < n; ++i) out.push_back({i, 0, k});
  for (int k = 1; k < r; ++k)
    for (int j = 1; j < n; ++j) out.push_back({n - j, j, k});
  for (int k = 1; k < r; ++k)
    for (int j = 1; j < n; ++j) out.push_back({0, n - j, k});
  for (int k = 1; k < r; ++k) triangle_rows(k);
  return out;
}

// The triangles of an order-n triangle's lattice at height k: up (i, j), (i+1, j), (i, j+1)
// and down (i+1, j), (i+1, j+1), (i, j+1).
std::vector<std::array<LatticePoint, 3>> lattice_triangles(int n, int k) {
  std::vector<std::array<LatticePoint, 3>> out;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + j < n; ++i) {
      out.push_back({{{i, j, k}, {i + 1, j, k}, {i, j + 1, k}}});
      if (i + j + 1 < n) out.push_back({{{i + 1, j, k}, {i + 1, j + 1, k}, {i, j + 1, k}}});
    }
  return out;
}

// An order-n tetrahedron's lattice: the tet at each lattice cube's corner, the octahedron
// beyond it cut into four along its diagonal from (i, j+1, k) to (i+1, j, k+1) (VTK's
// choice, vtkHigherOrderTetra's first linearization), and the upside-down tet beyond that.
void lattice_tetrahedra(int n, SubGrid& out) {
  for (int k = 0; k < n; ++k)
    for (int j = 0; j + k < n; ++j)
      for (int i = 0; i + j + k < n; ++i) {
        const int s = i + j + k;
        out.push_back({CellShape::Tetra, {{i, j, k}, {i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}}});
        if (s + 2 <= n) {
          const LatticePoint a{i, j + 1, k}, a2{i + 1, j, k + 1};
          const std::array<LatticePoint, 4> ring = {{{i + 1, j, k}, {i, j, k + 1}, {i, j + 1, k + 1}, {i + 1, j + 1, k}}};
          for (std::size_t m = 0; m < 4; ++m) out.push_back({CellShape::Tetra, {a, a2, ring[m], ring[(m + 1) % 4]}});
        }
        if (s + 3 <= n)
          out.push_back(
              {CellShape::Tetra, {{i + 1, j + 1, k}, {i + 1, j, k + 1}, {i, j + 1, k + 1}, {i + 1, j + 1, k + 1}}});
      }
}

// 1D Lagrange polynomial of node i of an order-n lattice on [0, 1], at x.
double lagrange_1d(int n, int i, double x) {
  double value = 1;
  for (int m = 0; m <= n; ++m)
    if (m != i) value *= (n * x - m) / (i - m);
  return value;
}

// The barycentric Lagrange polynomial of order n with exponent `alpha` at barycentric `b`.
double barycentric(int n, int alpha, double b) {
  double value = 1;
  for (int m = 0; m < alpha; ++m) value *= (n * b - m) / (m + 1);
  return value;
}

}  // namespace
}  // namespace lagrange_cells_detail

bool is_lagrange(std::uint8_t vtk_type) { return vtk_type >= kVtkLagrangeCurve && vtk_type <= kVtkLagrangeWedge; }

std::int64_t lagrange_node_count(std::uint8_t vtk_type, const LagrangeDegrees& d) {
  const std::int64_t p = d[0], q = d[1], r = d[2];
  switch (vtk_type) {
    case kVtkLagrangeCurve: return p + 1;
    case kVtkLagrangeTriangle: return (p + 1) * (p + 2) / 2;
    case kVtkLagrangeQuadrilateral: return (p + 1) * (q + 1);
    case kVtkLagrangeTetra: return (p + 1) * (p + 2) * (p + 3) / 6;
    case kVtkLagrangeHexahedron: return (p + 1) * (q + 1) * (r + 1);
    case kVtkLagrangeWedge: return (p + 1) * (p + 2) / 2 * (r + 1);
    default: return 0;
  }
}

std::string lagrange_degrees(std::uint8_t vtk_type, std::int64_t nodes, const double* given, LagrangeDegrees& out) {
  using lagrange_cells_detail::lagrange_name;
  const bool simplex = vtk_type == kVtkLagrangeTriangle || vtk_type == kVtkLagrangeTetra;
  if (given) {
    // The axes a type has: a curve r; a triangle or tetrahedron n (VTK writes it on each
    // axis; the first is taken); a quadrilateral r, s; a wedge n, t; a hexahedron all three.
    const int axes = vtk_type == kVtkLagrangeHexahedron ? 3 : vtk_type == kVtkLagrangeQuadrilateral ? 2 : 1;
    LagrangeDegrees d{};
    for (int a = 0; a < 3; ++a) {
      const bool used = a < axes || (vtk_type == kVtkLagrangeWedge && a == 2);
      if (!used) continue;
      const double v = given[a];
      if (!(v >= 1 && v <= 1000) || v != std::floor(v))
        return fmt::format("its HigherOrderDegrees are ({}, {}, {}): a {} needs whole degrees of 1 or more", given[0],
                           given[1], given[2], lagrange_name(vtk_type));
      d[static_cast<std::size_t>(a)] = static_cast<int>(v);
    }
    if (simplex) d = {d[0], d[0], vtk_type == kVtkLagrangeTetra ? d[0] : 0};
    if (vtk_type == kVtkLagrangeWedge && given[1] != given[0])
      return fmt::format("its HigherOrderDegrees are ({}, {}, {}): a Lagrange wedge's triangles have one order, its "
                         "first two degrees",
                         given[0], given[1], given[2]);
    if (vtk_type == kVtkLagrangeWedge) d[1] = d[0];
    if (lagrange_node_count(vtk_type, d) != nodes)
      return fmt::format("it has {} points, but its HigherOrderDegrees ({}, {}, {}) make a {} of {}", nodes, given[0],
                         given[1], given[2], lagrange_name(vtk_type), lagrange_node_count(vtk_type, d));
    out = d;
    return {};
  }
  // The order n whose count is `nodes`, searched upwards (counts grow with n).
  for (int n = 1; n <= 1000; ++n) {
    LagrangeDegrees d{};
    switch (vtk_type) {
      case kVtkLagrangeCurve: d = {n, 0, 0}; break;
      case kVtkLagrangeTriangle: d = {n, n, 0}; break;
      case kVtkLagrangeQuadrilateral: d = {n, n, 0}; break;
      case kVtkLagrangeTetra: d = {n, n, n}; break;
      default: d = {n, n, n}; break;
    }
    const std::int64_t count = lagrange_node_count(vtk_type, d);
    if (count == nodes) {
      out = d;
      return {};
    }
    if (count > nodes) break;
  }
  const char* counts = "";
  switch (vtk_type) {
    case kVtkLagrangeCurve: counts = "n + 1 (2 at least)"; break;
    case kVtkLagrangeTriangle: counts = "(n + 1)(n + 2)/2: 3, 6, 10, 15, ..."; break;
    case kVtkLagrangeQuadrilateral: counts = "(n + 1)^2 without HigherOrderDegrees: 4, 9, 16, ..."; break;
    case kVtkLagrangeTetra: counts = "(n + 1)(n + 2)(n + 3)/6: 4, 10, 20, 35, ..."; break;
    case kVtkLagrangeHexahedron: counts = "(n + 1)^3 without HigherOrderDegrees: 8, 27, 64, ..."; break;
    default: counts = "(n + 1)^2 (n + 2)/2 without HigherOrderDegrees: 6, 18, 40, ..."; break;
  }
  return fmt::format("it has {} points, which no order gives (a {} of order n has {})", nodes, lagrange_name(vtk_type),
                     counts);
}

std::vector<LatticePoint> lagrange_lattice(std::uint8_t vtk_type, const LagrangeDegrees& d) {
  using namespace lagrange_cells_detail;
  switch (vtk_type) {
    case kVtkLagrangeCurve: {
      Lattice out = {{0, 0, 0}, {d[0], 0, 0}};
      for (int i = 1; i < d[0]; ++i) out.push_back({i, 0, 0});
      return out;
    }
    case kVtkLagrangeTriangle: {
      std::vector<std::array<int, 2>> points;
      triangle_points(d[0], 0, points);
      Lattice out;
      for (const auto& [i, j] : points) out.push_back({i, j, 0});
      return out;
    }
    case kVtkLagrangeQuadrilateral: {
      Lattice out = quad_points(d[0], d[1], 0);
      for (int j = 1; j < d[1]; ++j)
        for (int i = 1; i < d[0]; ++i) out.push_back({i, j, 0});
      return out;
    }
    case kVtkLagrangeTetra: {
      Lattice out;
      tetra_points(d[0], 0, out);
      return out;
    }
    case kVtkLagrangeHexahedron:
      return hexahedron_points(d[0], d[1], d[2]);
    default:
      return wedge_points(d[0], d[2]);
  }
}

std::int64_t lagrange_sub_cell_count(std::uint8_t vtk_type, const LagrangeDegrees& d) {
  const std::int64_t p = d[0], q = d[1], r = d[2];
  switch (vtk_type) {
    case kVtkLagrangeCurve: return p;
    case kVtkLagrangeTriangle: return p * p;
    case kVtkLagrangeQuadrilateral: return p * q;
    case kVtkLagrangeTetra: return p * p * p;
    case kVtkLagrangeHexahedron: return p * q * r;
    case kVtkLagrangeWedge: return p * p * r;
    default: return 0;
  }
}

Vec3d lagrange_parametric(const LagrangeDegrees& d, const LatticePoint& p) {
  auto axis = [&](int a) { return d[a] == 0 ? 0.0 : static_cast<double>(p[a]) / d[a]; };
  return {axis(0), axis(1), axis(2)};
}

std::vector<std::pair<CellShape, std::vector<LatticePoint>>> lagrange_sub_grid(std::uint8_t vtk_type,
                                                                              const LagrangeDegrees& d) {
  using namespace lagrange_cells_detail;
  SubGrid out;
  switch (vtk_type) {
    case kVtkLagrangeCurve:
      for (int i = 0; i < d[0]; ++i) out.push_back({CellShape::Line, {{i, 0, 0}, {i + 1, 0, 0}}});
      break;
    case kVtkLagrangeTriangle:
      for (const auto& t : lattice_triangles(d[0], 0)) out.push_back({CellShape::Triangle, {t.begin(), t.end()}});
      break;
    case kVtkLagrangeQuadrilateral:
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i)
          out.push_back({CellShape::Quad, {{i, j, 0}, {i + 1, j, 0}, {i + 1, j + 1, 0}, {i, j + 1, 0}}});
      break;
    case kVtkLagrangeTetra:
      lattice_tetrahedra(d[0], out);
      break;
    case kVtkLagrangeHexahedron:
      for (int k = 0; k < d[2]; ++k)
        for (int j = 0; j < d[1]; ++j)
          for (int i = 0; i < d[0]; ++i) {
            std::vector<LatticePoint> v;
            for (int dk : {0, 1})
              for (const auto& [di, dj] : std::array<std::array<int, 2>, 4>{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}})
                v.push_back({i + di, j + dj, k + dk});
            out.push_back({CellShape::Hexahedron, std::move(v)});
          }
      break;
    default:
      for (int k = 0; k < d[2]; ++k)
        for (const auto& t : lattice_triangles(d[0], k)) {
          std::vector<LatticePoint> v(t.begin(), t.end());
          for (const LatticePoint& p : t) v.push_back({p[0], p[1], k + 1});
          out.push_back({CellShape::Wedge, std::move(v)});
        }
      break;
  }
  return out;
}

void lagrange_shape_functions(std::uint8_t vtk_type, const LagrangeDegrees& d, std::span<const LatticePoint> lattice,
                              const Vec3d& r, std::span<double> out) {
  using lagrange_cells_detail::barycentric;
  using lagrange_cells_detail::lagrange_1d;
  const int n = d[0];
  for (std::size_t k = 0; k < lattice.size(); ++k) {
    const auto& [i, j, l] = lattice[k];
    switch (vtk_type) {
      case kVtkLagrangeTriangle:
        out[k] = barycentric(n, n - i - j, 1 - r.x - r.y) * barycentric(n, i, r.x) * barycentric(n, j, r.y);
        break;
      case kVtkLagrangeTetra:
        out[k] = barycentric(n, n - i - j - l, 1 - r.x - r.y - r.z) * barycentric(n, i, r.x) *
                 barycentric(n, j, r.y) * barycentric(n, l, r.z);
        break;
      case kVtkLagrangeWedge:
        out[k] = barycentric(n, n - i - j, 1 - r.x - r.y) * barycentric(n, i, r.x) * barycentric(n, j, r.y) *
                 lagrange_1d(d[2], l, r.z);
        break;
      default:  // curve, quadrilateral, hexahedron: a product over the axes it has
        out[k] = lagrange_1d(d[0], i, r.x) * (d[1] > 0 ? lagrange_1d(d[1], j, r.y) : 1.0) *
                 (d[2] > 0 ? lagrange_1d(d[2], l, r.z) : 1.0);
        break;
    }
  }
}

}  // namespace strata::mesh
