#include "mesh/nonlinear_cells.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/cell_interpolation.hpp"

namespace strata::mesh {
// (a named namespace: unity builds join this layer's files, whose anonymous ones are one)
namespace nonlinear_cells_detail {
namespace {

constexpr std::array kNonlinearTypes{
    NonlinearType{15, "pentagonal prism", 10, CellShape::Wedge},
    NonlinearType{16, "hexagonal prism", 12, CellShape::Wedge},
    NonlinearType{21, "quadratic edge", 3, CellShape::Line},
    NonlinearType{22, "quadratic triangle", 6, CellShape::Triangle},
    NonlinearType{23, "quadratic quad", 8, CellShape::Quad},
    NonlinearType{24, "quadratic tetra", 10, CellShape::Tetra},
    NonlinearType{25, "quadratic hexahedron", 20, CellShape::Hexahedron},
    NonlinearType{26, "quadratic wedge", 15, CellShape::Wedge},
    NonlinearType{27, "quadratic pyramid", 13, CellShape::Pyramid},
    NonlinearType{28, "biquadratic quad", 9, CellShape::Quad},
    NonlinearType{29, "triquadratic hexahedron", 27, CellShape::Hexahedron},
    NonlinearType{30, "quadratic linear quad", 6, CellShape::Quad},
    NonlinearType{31, "quadratic linear wedge", 12, CellShape::Wedge},
    NonlinearType{32, "biquadratic quadratic wedge", 18, CellShape::Wedge},
    NonlinearType{33, "biquadratic quadratic hexahedron", 24, CellShape::Hexahedron},
    NonlinearType{34, "biquadratic triangle", 7, CellShape::Triangle},
    NonlinearType{kVtkPolyhedron, "polyhedron", 0, CellShape::Tetra},
    NonlinearType{kVtkLagrangeCurve, "Lagrange curve", -1, CellShape::Line},
    NonlinearType{kVtkLagrangeTriangle, "Lagrange triangle", -1, CellShape::Triangle},
    NonlinearType{kVtkLagrangeQuadrilateral, "Lagrange quadrilateral", -1, CellShape::Quad},
    NonlinearType{kVtkLagrangeTetra, "Lagrange tetra", -1, CellShape::Tetra},
    NonlinearType{kVtkLagrangeHexahedron, "Lagrange hexahedron", -1, CellShape::Hexahedron},
    NonlinearType{kVtkLagrangeWedge, "Lagrange wedge", -1, CellShape::Wedge},
};

// ---- Building blocks ------------------------------------------------------------------

void add_point(CellSplit& out, std::span<const std::int32_t> nodes, std::span<const double> weights) {
  out.nodes.insert(out.nodes.end(), nodes.begin(), nodes.end());
  out.weights.insert(out.weights.end(), weights.begin(), weights.end());
  out.added_begin.push_back(static_cast<std::int32_t>(out.nodes.size()));
}

void add_cell(CellSplit& out, CellShape shape, std::span<const std::int32_t> refs) {
  out.shapes.push_back(shape);
  out.refs.insert(out.refs.end(), refs.begin(), refs.end());
  out.ref_begin.push_back(static_cast<std::int32_t>(out.refs.size()));
}

// The same cell with the opposite orientation (VTK's ordering mirrored).
void flip(CellShape shape, std::span<std::int32_t> v) {
  switch (shape) {
    case CellShape::Tetra:
      std::swap(v[1], v[2]);
      break;
    case CellShape::Pyramid:
      std::swap(v[1], v[3]);
      break;
    case CellShape::Wedge:
      std::swap(v[1], v[2]), std::swap(v[4], v[5]);
      break;
    case CellShape::Hexahedron:
      std::swap(v[1], v[3]), std::swap(v[5], v[7]);
      break;
    default:
      break;
  }
}

// A cell of a fixed node layout: each node's parametric coordinates and the points its
// level-1 split adds. Face centres use the serendipity face's weights (-1/4 at its corners,
// 1/2 at its mid-edge nodes), the HEX20's centre its own (-1/4 at corners, 1/4 at mid-edges):
// both reproduce every quadratic function, so a field quadratic in x comes out exact.
struct AddedRule {
  std::vector<std::int32_t> corners, mids;
  double corner_weight, mid_weight;
};

AddedRule face_centre(std::vector<std::int32_t> corners, std::vector<std::int32_t> mids) {
  return {std::move(corners), std::move(mids), -0.25, 0.5};
}

// Sub-cells as lists of parametric points (the lattice of half steps).
using SubCell = std::pair<CellShape, std::vector<Vec3d>>;

struct Layout {
  std::vector<Vec3d> params;  // per node
  std::vector<AddedRule> added;
  std::vector<SubCell> cells;
};

std::vector<SubCell> lattice_lines() {
  return {{CellShape::Line, {{0, 0, 0}, {0.5, 0, 0}}}, {CellShape::Line, {{0.5, 0, 0}, {1, 0, 0}}}};
}

// The four triangles of a triangle's level-1 split, at height z.
std::array<std::array<Vec3d, 3>, 4> half_triangles(double z) {
  return {{{Vec3d{0, 0, z}, Vec3d{0.5, 0, z}, Vec3d{0, 0.5, z}},
           {Vec3d{0.5, 0, z}, Vec3d{1, 0, z}, Vec3d{0.5, 0.5, z}},
           {Vec3d{0, 0.5, z}, Vec3d{0.5, 0.5, z}, Vec3d{0, 1, z}},
           {Vec3d{0.5, 0, z}, Vec3d{0.5, 0.5, z}, Vec3d{0, 0.5, z}}}};
}

std::vector<SubCell> lattice_triangles() {
  std::vector<SubCell> cells;
  for (const auto& t : half_triangles(0)) cells.push_back({CellShape::Triangle, {t.begin(), t.end()}});
  return cells;
}

// Quads [x0, x0 + dx] x [y0, y0 + dy] tiling the unit square.
std::vector<SubCell> lattice_quads(double dx, double dy) {
  std::vector<SubCell> cells;
  for (double y = 0; y < 1; y += dy)
    for (double x = 0; x < 1; x += dx)
      cells.push_back({CellShape::Quad, {{x, y, 0}, {x + dx, y, 0}, {x + dx, y + dy, 0}, {x, y + dy, 0}}});
  return cells;
}

std::vector<SubCell> lattice_hexahedra() {
  std::vector<SubCell> cells;
  for (double z : {0.0, 0.5})
    for (double y : {0.0, 0.5})
      for (double x : {0.0, 0.5}) {
        std::vector<Vec3d> v;
        for (double dz : {0.0, 0.5})
          for (auto [dx, dy] : {std::pair{0.0, 0.0}, {0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}})
            v.push_back({x + dx, y + dy, z + dz});
        cells.push_back({CellShape::Hexahedron, std::move(v)});
      }
  return cells;
}

// Wedges between the triangles' layers at heights `layers` (consecutive pairs).
std::vector<SubCell> lattice_wedges(std::vector<double> layers) {
  std::vector<SubCell> cells;
  for (std::size_t l = 0; l + 1 < layers.size(); ++l) {
    const auto bottom = half_triangles(layers[l]);
    const auto top = half_triangles(layers[l + 1]);
    for (std::size_t t = 0; t < 4; ++t) {
      std::vector<Vec3d> v(bottom[t].begin(), bottom[t].end());
      v.insert(v.end(), top[t].begin(), top[t].end());
      cells.push_back({CellShape::Wedge, std::move(v)});
    }
  }
  return cells;
}

// Parametric coordinates of the nodes, as VTK lists them (vtkCell::GetParametricCoords).
const std::vector<Vec3d> kTri6 = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}};
const std::vector<Vec3d> kQuad8 = {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},   {0, 1, 0},
                                   {0.5, 0, 0}, {1, 0.5, 0}, {0.5, 1, 0}, {0, 0.5, 0}};

std::vector<Vec3d> hex20() {
  return {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},   {0, 1, 0},   {0, 0, 1},   {1, 0, 1},   {1, 1, 1},
          {0, 1, 1},   {0.5, 0, 0}, {1, 0.5, 0}, {0.5, 1, 0}, {0, 0.5, 0}, {0.5, 0, 1}, {1, 0.5, 1},
          {0.5, 1, 1}, {0, 0.5, 1}, {0, 0, 0.5}, {1, 0, 0.5}, {1, 1, 0.5}, {0, 1, 0.5}};
}

std::vector<Vec3d> wedge12() {
  return {{0, 0, 0},   {1, 0, 0},     {0, 1, 0},   {0, 0, 1},   {1, 0, 1},     {0, 1, 1},
          {0.5, 0, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}, {0.5, 0, 1}, {0.5, 0.5, 1}, {0, 0.5, 1}};
}

std::vector<Vec3d> wedge15() {
  auto p = wedge12();
  p.insert(p.end(), {{0, 0, 0.5}, {1, 0, 0.5}, {0, 1, 0.5}});
  return p;
}

Layout layout_of(std::uint8_t vtk_type) {
  switch (vtk_type) {
    case 21:
      return {{{0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}}, {}, lattice_lines()};
    case 22:
      return {kTri6, {}, lattice_triangles()};
    case 23:
      return {kQuad8, {face_centre({0, 1, 2, 3}, {4, 5, 6, 7})}, lattice_quads(0.5, 0.5)};
    case 28: {
      auto p = kQuad8;
      p.push_back({0.5, 0.5, 0});
      return {p, {}, lattice_quads(0.5, 0.5)};
    }
    case 30:
      return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0, 0}, {0.5, 1, 0}}, {}, lattice_quads(0.5, 1)};
    case 25: {
      std::vector<AddedRule> added = {
          face_centre({0, 3, 7, 4}, {11, 19, 15, 16}),
          face_centre({1, 2, 6, 5}, {9, 18, 13, 17}),
          face_centre({0, 1, 5, 4}, {8, 17, 12, 16}),
          face_centre({3, 2, 6, 7}, {10, 18, 14, 19}),
          face_centre({0, 1, 2, 3}, {8, 9, 10, 11}),
          face_centre({4, 5, 6, 7}, {12, 13, 14, 15}),
          AddedRule{{0, 1, 2, 3, 4, 5, 6, 7}, {8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19}, -0.25, 0.25}};
      return {hex20(), std::move(added), lattice_hexahedra()};
    }
    case 29: {
      auto p = hex20();
      p.insert(
          p.end(),
          {{0, 0.5, 0.5}, {1, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 1, 0.5}, {0.5, 0.5, 0}, {0.5, 0.5, 1}, {0.5, 0.5, 0.5}});
      return {p, {}, lattice_hexahedra()};
    }
    case 33: {  // HEX20 and the centres of its four side faces; the bottom, top and centre added
      auto p = hex20();
      p.insert(p.end(), {{0, 0.5, 0.5}, {1, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 1, 0.5}});
      return {p,
              {face_centre({0, 1, 2, 3}, {8, 9, 10, 11}), face_centre({4, 5, 6, 7}, {12, 13, 14, 15}),
               face_centre({16, 17, 18, 19}, {20, 21, 22, 23})},
              lattice_hexahedra()};
    }
    case 26:
      return {wedge15(),
              {face_centre({0, 1, 4, 3}, {6, 13, 9, 12}), face_centre({1, 2, 5, 4}, {7, 14, 10, 13}),
               face_centre({2, 0, 3, 5}, {8, 12, 11, 14})},
              lattice_wedges({0, 0.5, 1})};
    case 31:
      return {wedge12(), {}, lattice_wedges({0, 1})};
    case 32: {
      auto p = wedge15();
      p.insert(p.end(), {{0.5, 0, 0.5}, {0.5, 0.5, 0.5}, {0, 0.5, 0.5}});
      return {p, {}, lattice_wedges({0, 0.5, 1})};
    }
    default:
      return {};
  }
}

double distance_squared(const Vec3d& a, const Vec3d& b) {
  const Vec3d d = a - b;
  return dot(d, d);
}

// Orients the 3D sub-cells of `split` as their parent, a `parent` cell whose first nodes
// are its corners, on the parametric coordinates `params` of its nodes and added points.
// (VTK's wedges are inside out in their own parametric space: their first triangle faces
// away from the second, so a sub-wedge is right when its sign is the parent's.)
void orient(CellSplit& split, std::span<const Vec3d> params, CellShape parent) {
  const double parent_sign = cell_measure(parent, params.first(static_cast<std::size_t>(vertex_count(parent))));
  for (std::size_t c = 0; c < split.cell_count(); ++c) {
    const CellShape shape = split.shapes[c];
    if (shape_info(shape).dimension != 3) continue;
    std::span<std::int32_t> refs(split.refs.data() + split.ref_begin[c],
                                 static_cast<std::size_t>(split.ref_begin[c + 1] - split.ref_begin[c]));
    std::array<Vec3d, kMaxCellVertices> p{};
    for (std::size_t k = 0; k < refs.size(); ++k) p[k] = params[static_cast<std::size_t>(refs[k])];
    if (cell_measure(shape, std::span<const Vec3d>(p.data(), refs.size())) * parent_sign < 0) flip(shape, refs);
  }
}

// The level-1 split of a layout: each sub-cell vertex is the node or added point at that
// parametric point.
CellSplit lattice_split(const Layout& layout, CellShape parent) {
  CellSplit split;
  std::vector<Vec3d> params = layout.params;
  for (const AddedRule& rule : layout.added) {
    std::vector<std::int32_t> nodes = rule.corners;
    nodes.insert(nodes.end(), rule.mids.begin(), rule.mids.end());
    std::vector<double> weights(rule.corners.size(), rule.corner_weight);
    weights.resize(nodes.size(), rule.mid_weight);
    add_point(split, nodes, weights);
    Vec3d centre{};
    for (std::int32_t n : rule.corners) centre += layout.params[static_cast<std::size_t>(n)];
    params.push_back(centre / static_cast<double>(rule.corners.size()));
  }
  for (const auto& [shape, points] : layout.cells) {
    std::vector<std::int32_t> refs;
    for (const Vec3d& p : points) {
      const auto at =
          std::find_if(params.begin(), params.end(), [&](const Vec3d& q) { return distance_squared(p, q) < 1e-12; });
      if (at == params.end()) fail("internal: no node at ({}, {}, {}) of a tessellation table", p.x, p.y, p.z);
      refs.push_back(static_cast<std::int32_t>(at - params.begin()));
    }
    add_cell(split, shape, refs);
  }
  orient(split, params, parent);
  return split;
}

const CellSplit& lattice_table(std::uint8_t vtk_type) {
  static const std::map<std::uint8_t, CellSplit> tables = [] {
    std::map<std::uint8_t, CellSplit> t;
    for (std::uint8_t type : {21, 22, 23, 25, 26, 28, 29, 30, 31, 32, 33})
      t[type] = lattice_split(layout_of(type), nonlinear_type(type)->corner_shape);
    return t;
  }();
  return tables.at(vtk_type);
}

// ---- Cells with splits of their own ----------------------------------------------------

// TETRA10: a tet at each corner and four around the inner octahedron's diagonal. The three
// diagonals join the mid-edge nodes of opposite edges; the shortest is taken (the best
// shaped tets, and VTK's choice), each listed with the ring of the other four nodes.
constexpr std::array<std::array<std::int32_t, 6>, 3> kTetraDiagonals = {
    {{4, 9, 5, 6, 7, 8}, {5, 7, 4, 6, 9, 8}, {6, 8, 4, 5, 9, 7}}};

std::vector<Vec3d> tetra10() {
  return {{0, 0, 0},     {1, 0, 0},   {0, 1, 0},   {0, 0, 1},     {0.5, 0, 0},
          {0.5, 0.5, 0}, {0, 0.5, 0}, {0, 0, 0.5}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
}

CellSplit tetra_table(int diagonal) {
  const std::vector<Vec3d> params = tetra10();
  CellSplit split;
  for (const auto& t :
       std::array<std::array<std::int32_t, 4>, 4>{{{0, 4, 6, 7}, {4, 1, 5, 8}, {6, 5, 2, 9}, {7, 8, 9, 3}}})
    add_cell(split, CellShape::Tetra, t);
  const auto& d = kTetraDiagonals[static_cast<std::size_t>(diagonal)];
  for (std::size_t k = 0; k < 4; ++k)
    add_cell(split, CellShape::Tetra, std::array{d[0], d[1], d[2 + k], d[2 + (k + 1) % 4]});
  orient(split, params, CellShape::Tetra);
  return split;
}

int shortest_tetra_diagonal(std::span<const Vec3d> nodes) {
  int best = 0;
  double best_length = 0;
  for (int d = 0; d < 3; ++d) {
    const auto& diagonal = kTetraDiagonals[static_cast<std::size_t>(d)];
    const double l =
        distance_squared(nodes[static_cast<std::size_t>(diagonal[0])], nodes[static_cast<std::size_t>(diagonal[1])]);
    if (d == 0 || l < best_length) best = d, best_length = l;
  }
  return best;
}

// PYRAMID13 (as vtkQuadraticPyramid): the base centre is added; four pyramids on the base,
// one under the apex, one upside down between them, and four tets in the gaps.
std::vector<Vec3d> pyramid13() {
  return {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},   {0, 1, 0},         {0.5, 0.5, 1},     {0.5, 0, 0},       {1, 0.5, 0},
          {0.5, 1, 0}, {0, 0.5, 0}, {0.25, 0.25, 0.5}, {0.75, 0.25, 0.5}, {0.75, 0.75, 0.5}, {0.25, 0.75, 0.5}};
}

CellSplit pyramid_table() {
  std::vector<Vec3d> params = pyramid13();
  params.push_back({0.5, 0.5, 0});  // the base centre it adds
  CellSplit split;
  add_point(split, std::array<std::int32_t, 8>{0, 1, 2, 3, 5, 6, 7, 8},
            std::array{-0.25, -0.25, -0.25, -0.25, 0.5, 0.5, 0.5, 0.5});
  for (const auto& p : std::array<std::array<std::int32_t, 5>, 6>{{{0, 5, 13, 8, 9},
                                                                   {5, 1, 6, 13, 10},
                                                                   {13, 6, 2, 7, 11},
                                                                   {8, 13, 7, 3, 12},
                                                                   {9, 10, 11, 12, 4},
                                                                   {9, 12, 11, 10, 13}}})
    add_cell(split, CellShape::Pyramid, p);
  for (const auto& t :
       std::array<std::array<std::int32_t, 4>, 4>{{{5, 10, 9, 13}, {6, 11, 10, 13}, {7, 12, 11, 13}, {8, 9, 12, 13}}})
    add_cell(split, CellShape::Tetra, t);
  orient(split, params, CellShape::Pyramid);
  return split;
}

// BiQuadratic triangle: six triangles around its centre node.
CellSplit triangle7_table() {
  CellSplit split;
  for (const auto& t :
       std::array<std::array<std::int32_t, 3>, 6>{{{0, 3, 6}, {3, 1, 6}, {1, 4, 6}, {4, 2, 6}, {2, 5, 6}, {5, 0, 6}}})
    add_cell(split, CellShape::Triangle, t);
  return split;
}

// Prisms: wedges fanned from the centres of the bottom and top polygons (nodes 0..n-1 and
// n..2n-1). VTK orders a prism's polygons counter-clockwise seen from the top, a wedge's
// triangles clockwise: each wedge takes the polygon's edge backwards.
void split_prism(int n, CellSplit& out) {
  std::vector<std::int32_t> bottom(static_cast<std::size_t>(n)), top(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) bottom[static_cast<std::size_t>(k)] = k, top[static_cast<std::size_t>(k)] = n + k;
  const std::vector<double> weights(static_cast<std::size_t>(n), 1.0 / n);
  add_point(out, bottom, weights);
  add_point(out, top, weights);
  const std::int32_t cb = 2 * n, ct = 2 * n + 1;
  for (int k = 0; k < n; ++k) {
    const std::int32_t a = k, b = (k + 1) % n;
    add_cell(out, CellShape::Wedge, std::array{cb, b, a, ct, b + n, a + n});
  }
}

// Polyhedron: a pyramid or tetrahedra from the centre to each face, faces of more than
// four vertices fanned from their own centre (shared with the neighbour across the face,
// whatever vertex either lists first). Faces are taken as outward; if the cell comes out
// with a negative volume they pointed inward, and every sub-cell is flipped.
void split_polyhedron(std::span<const Vec3d> nodes, std::span<const std::int32_t> faces, CellSplit& out) {
  const auto node_count = static_cast<std::int32_t>(nodes.size());
  std::vector<std::int32_t> all(nodes.size());
  for (std::int32_t k = 0; k < node_count; ++k) all[static_cast<std::size_t>(k)] = k;
  add_point(out, all, std::vector<double>(nodes.size(), 1.0 / static_cast<double>(nodes.size())));
  std::vector<Vec3d> where(nodes.begin(), nodes.end());
  Vec3d centre{};
  for (const Vec3d& p : nodes) centre += p;
  where.push_back(centre / static_cast<double>(nodes.size()));
  const std::int32_t apex = node_count;
  std::size_t at = 1;
  for (std::int32_t f = 0; f < faces[0]; ++f) {
    const std::size_t n = static_cast<std::size_t>(faces[at]);
    std::span<const std::int32_t> v = faces.subspan(at + 1, n);
    at += n + 1;
    if (n == 3) {
      add_cell(out, CellShape::Tetra, std::array{v[0], v[2], v[1], apex});
    } else if (n == 4) {
      add_cell(out, CellShape::Pyramid, std::array{v[0], v[3], v[2], v[1], apex});
    } else {
      add_point(out, v, std::vector<double>(n, 1.0 / static_cast<double>(n)));
      Vec3d face_centre{};
      for (std::int32_t k : v) face_centre += nodes[static_cast<std::size_t>(k)];
      where.push_back(face_centre / static_cast<double>(n));
      const auto middle = static_cast<std::int32_t>(where.size() - 1);
      for (std::size_t k = 0; k < n; ++k)
        add_cell(out, CellShape::Tetra, std::array{v[(k + 1) % n], v[k], middle, apex});
    }
  }
  double volume = 0;
  for (std::size_t c = 0; c < out.cell_count(); ++c) {
    std::array<Vec3d, 5> p{};
    const auto begin = static_cast<std::size_t>(out.ref_begin[c]);
    const auto count = static_cast<std::size_t>(out.ref_begin[c + 1]) - begin;
    for (std::size_t k = 0; k < count; ++k) p[k] = where[static_cast<std::size_t>(out.refs[begin + k])];
    volume += cell_measure(out.shapes[c], std::span<const Vec3d>(p.data(), count));
  }
  if (volume >= 0) return;
  for (std::size_t c = 0; c < out.cell_count(); ++c)
    flip(out.shapes[c], std::span<std::int32_t>(out.refs.data() + out.ref_begin[c],
                                                static_cast<std::size_t>(out.ref_begin[c + 1] - out.ref_begin[c])));
}


// ---- Lagrange cells --------------------------------------------------------------------

// The level-1 split of a Lagrange cell: the linear cells of its lattice, on its nodes.
CellSplit lagrange_table(std::uint8_t vtk_type, const LagrangeDegrees& degrees) {
  const std::vector<LatticePoint> lattice = lagrange_lattice(vtk_type, degrees);
  std::map<LatticePoint, std::int32_t> index;
  std::vector<Vec3d> params;
  for (std::size_t k = 0; k < lattice.size(); ++k) {
    index[lattice[k]] = static_cast<std::int32_t>(k);
    params.push_back(lagrange_parametric(degrees, lattice[k]));
  }
  CellSplit split;
  std::vector<std::int32_t> refs;
  for (const auto& [shape, points] : lagrange_sub_grid(vtk_type, degrees)) {
    refs.clear();
    for (const LatticePoint& p : points) refs.push_back(index.at(p));
    add_cell(split, shape, refs);
  }
  orient(split, params, nonlinear_type(vtk_type)->corner_shape);
  return split;
}

// ---- Levels above 1 --------------------------------------------------------------------

// A linear cell in its parent's parametric space.
struct ParametricCell {
  CellShape shape;
  std::vector<Vec3d> vertices;
};

// The quadratic type whose level-1 split halves a linear cell of a shape, with the edges
// its mid-edge nodes sit on, in VTK's order.
struct HalvingRule {
  std::uint8_t quadratic_type;
  std::vector<std::array<std::size_t, 2>> mid_edges;
};

const HalvingRule& halving_rule(CellShape shape) {
  static const std::map<CellShape, HalvingRule> rules = {
      {CellShape::Line, {21, {{0, 1}}}},
      {CellShape::Triangle, {22, {{0, 1}, {1, 2}, {2, 0}}}},
      {CellShape::Quad, {23, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}}},
      {CellShape::Tetra, {24, {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}}},
      {CellShape::Hexahedron,
       {25, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}}},
      {CellShape::Wedge, {26, {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}}}},
      {CellShape::Pyramid, {27, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}}}},
  };
  return rules.at(shape);
}

// The cells of `split`, of a cell whose nodes sit at `params`, with their vertices at the
// nodes' parameters or the added points' (weighted sums of those).
std::vector<ParametricCell> parametric_cells(const CellSplit& split, std::vector<Vec3d> params) {
  const std::size_t node_count = params.size();
  for (std::size_t k = 0; k < split.added_count(); ++k) {
    Vec3d p{};
    for (auto w = static_cast<std::size_t>(split.added_begin[k]); w < static_cast<std::size_t>(split.added_begin[k + 1]);
         ++w)
      p += params[static_cast<std::size_t>(split.nodes[w])] * split.weights[w];
    params.push_back(p);
  }
  std::vector<ParametricCell> cells;
  for (std::size_t c = 0; c < split.cell_count(); ++c) {
    ParametricCell cell{split.shapes[c], {}};
    for (auto r = static_cast<std::size_t>(split.ref_begin[c]); r < static_cast<std::size_t>(split.ref_begin[c + 1]); ++r)
      cell.vertices.push_back(params[static_cast<std::size_t>(split.refs[r])]);
    cells.push_back(std::move(cell));
  }
  (void)node_count;
  return cells;
}

// Halves `cell` once: the level-1 split of the quadratic cell of its shape, edges straight.
void halve(const ParametricCell& cell, std::vector<ParametricCell>& out) {
  const HalvingRule& rule = halving_rule(cell.shape);
  std::vector<Vec3d> nodes = cell.vertices;
  for (const auto& [a, b] : rule.mid_edges) nodes.push_back((cell.vertices[a] + cell.vertices[b]) * 0.5);
  CellSplit scratch;
  const CellSplit& split = cell_split(*nonlinear_type(rule.quadratic_type), 1, nodes, {}, {}, scratch);
  for (ParametricCell& c : parametric_cells(split, nodes)) out.push_back(std::move(c));
}

// True when parametric point `p` lies on the boundary of the reference cell of `shape`.
bool on_boundary(CellShape shape, const Vec3d& p) {
  auto zero = [](double v) { return std::abs(v) < 1e-9; };
  auto one = [](double v) { return std::abs(v - 1) < 1e-9; };
  switch (shape) {
    case CellShape::Line: return zero(p.x) || one(p.x);
    case CellShape::Triangle: return zero(p.x) || zero(p.y) || one(p.x + p.y);
    case CellShape::Quad: return zero(p.x) || one(p.x) || zero(p.y) || one(p.y);
    case CellShape::Tetra: return zero(p.x) || zero(p.y) || zero(p.z) || one(p.x + p.y + p.z);
    case CellShape::Wedge: return zero(p.x) || zero(p.y) || one(p.x + p.y) || zero(p.z) || one(p.z);
    default: return zero(p.x) || one(p.x) || zero(p.y) || one(p.y) || zero(p.z) || one(p.z);
  }
}

// The split at `level` > 1 of a cell whose level-1 split is `level1`: its cells halved
// level - 1 times in parametric space, every point that is no node added with the weights
// of `interpolation` there, rounded to 2^-40 (so that the cells on either side of a face
// weight its points alike) and those that round to 0 left out.
CellSplit refined_table(const CellSplit& level1, const CellInterpolation& interpolation, CellShape parent, int level) {
  const std::span<const Vec3d> node_params = interpolation.nodes();
  std::vector<ParametricCell> cells = parametric_cells(level1, {node_params.begin(), node_params.end()});
  for (int l = 1; l < level; ++l) {
    std::vector<ParametricCell> next;
    next.reserve(cells.size() * 8);
    for (const ParametricCell& c : cells) halve(c, next);
    cells = std::move(next);
  }
  using Key = std::array<std::int64_t, 3>;
  auto key = [](const Vec3d& p) { return Key{std::llround(p.x * 1e9), std::llround(p.y * 1e9), std::llround(p.z * 1e9)}; };
  std::map<Key, std::int32_t> ref_at;
  const auto node_count = static_cast<std::int32_t>(node_params.size());
  for (std::int32_t k = 0; k < node_count; ++k) ref_at[key(node_params[static_cast<std::size_t>(k)])] = k;
  std::vector<Vec3d> params(node_params.begin(), node_params.end());
  CellSplit split;
  std::vector<double> weights(node_params.size()), kept;
  std::vector<std::int32_t> nodes, refs;
  for (const ParametricCell& c : cells) {
    refs.clear();
    for (const Vec3d& p : c.vertices) {
      const auto [at, inserted] = ref_at.try_emplace(key(p), static_cast<std::int32_t>(params.size()));
      if (inserted) {
        interpolation.weights(p, weights);
        nodes.clear(), kept.clear();
        for (std::size_t n = 0; n < weights.size(); ++n) {
          const double w = std::ldexp(static_cast<double>(std::llround(std::ldexp(weights[n], 40))), -40);
          if (w != 0) nodes.push_back(static_cast<std::int32_t>(n)), kept.push_back(w);
        }
        add_point(split, nodes, kept);
        split.shared.push_back(on_boundary(parent, p) ? 1 : 0);
        params.push_back(p);
      }
      refs.push_back(at->second);
    }
    add_cell(split, c.shape, refs);
  }
  orient(split, params, parent);
  return split;
}

// The split of a type at a level (and, for the quadratic tet, a diagonal), built anew.
CellSplit build_table(const NonlinearType& type, int level, int diagonal, const LagrangeDegrees& degrees) {
  if (level <= 0) {
    std::array<std::int32_t, kMaxCellVertices> corners{};
    const int n = vertex_count(type.corner_shape);
    for (int k = 0; k < n; ++k) corners[static_cast<std::size_t>(k)] = k;
    CellSplit split;
    add_cell(split, type.corner_shape, std::span<const std::int32_t>(corners.data(), static_cast<std::size_t>(n)));
    return split;
  }
  if (level == 1) {
    if (is_lagrange(type.vtk_type)) return lagrange_table(type.vtk_type, degrees);
    switch (type.vtk_type) {
      case 24: return tetra_table(diagonal);
      case 27: return pyramid_table();
      case 34: return triangle7_table();
      default: return lattice_table(type.vtk_type);
    }
  }
  const CellInterpolation* interpolation = CellInterpolation::of(type.vtk_type, degrees);
  const CellSplit level1 = build_table(type, 1, diagonal, degrees);
  if (!interpolation) return level1;  // (the quadratic pyramid)
  return refined_table(level1, *interpolation, type.corner_shape, level);
}

}  // namespace
}  // namespace nonlinear_cells_detail

void CellSplit::clear() {
  added_begin.assign(1, 0);
  nodes.clear();
  weights.clear();
  shapes.clear();
  ref_begin.assign(1, 0);
  refs.clear();
  shared.clear();
}

const NonlinearType* nonlinear_type(std::uint8_t vtk_type) {
  for (const NonlinearType& type : nonlinear_cells_detail::kNonlinearTypes)
    if (type.vtk_type == vtk_type) return &type;
  return nullptr;
}

const CellSplit& cell_split(const NonlinearType& type, int level, std::span<const Vec3d> nodes,
                            std::span<const std::int32_t> faces, const LagrangeDegrees& degrees, CellSplit& scratch) {
  if (type.vtk_type == kVtkPolyhedron) {
    scratch.clear();
    nonlinear_cells_detail::split_polyhedron(nodes, faces, scratch);
    return scratch;
  }
  const bool prism = type.vtk_type == 15 || type.vtk_type == 16;
  level = prism ? 0 : std::clamp(level, 0, kMaxSubdivision);
  const int diagonal = type.vtk_type == 24 && level >= 1 ? nonlinear_cells_detail::shortest_tetra_diagonal(nodes) : 0;
  const LagrangeDegrees key_degrees = is_lagrange(type.vtk_type) ? degrees : LagrangeDegrees{};
  // Built once per key, kept for the program's life. Recursive: a table above level 1
  // halves its cells with the level-1 tables of the linear shapes.
  static std::recursive_mutex mutex;
  static std::map<std::tuple<std::uint8_t, int, int, LagrangeDegrees>, std::unique_ptr<CellSplit>> tables;
  const std::lock_guard lock(mutex);
  const auto key = std::tuple{type.vtk_type, level, diagonal, key_degrees};
  if (const auto at = tables.find(key); at != tables.end()) return *at->second;
  CellSplit table;
  if (prism)
    nonlinear_cells_detail::split_prism(type.vtk_type == 15 ? 5 : 6, table);
  else
    table = nonlinear_cells_detail::build_table(type, level, diagonal, key_degrees);
  return *tables.emplace(key, std::make_unique<CellSplit>(std::move(table))).first->second;
}

void split_cell(const NonlinearType& type, int level, std::span<const Vec3d> nodes, std::span<const std::int32_t> faces,
                CellSplit& out, const LagrangeDegrees& degrees) {
  CellSplit scratch;
  const CellSplit& split = cell_split(type, level, nodes, faces, degrees, scratch);
  out = &split == &scratch ? std::move(scratch) : split;
}

std::vector<Vec3d> nonlinear_parametric_nodes(std::uint8_t vtk_type) {
  using namespace nonlinear_cells_detail;
  switch (vtk_type) {
    case 24: return tetra10();
    case 27: return pyramid13();
    case 34: {
      std::vector<Vec3d> p = kTri6;
      p.push_back({1.0 / 3, 1.0 / 3, 0});
      return p;
    }
    default: return nonlinear_type(vtk_type) ? layout_of(vtk_type).params : std::vector<Vec3d>{};
  }
}

std::string polyhedron_problem(std::span<const std::int32_t> faces, std::span<const std::int64_t> point_ids) {
  const auto node_count = static_cast<std::int32_t>(point_ids.size());
  if (faces.empty() || faces[0] < 4)
    return fmt::format("it has {} faces (a polyhedron has 4 at least)", faces.empty() ? 0 : faces[0]);
  std::map<std::pair<std::int32_t, std::int32_t>, int> edge_uses;
  std::size_t at = 1;
  for (std::int32_t f = 0; f < faces[0]; ++f) {
    if (at >= faces.size()) return fmt::format("its faces stream ends inside face {} of {}", f, faces[0]);
    const std::int32_t n = faces[at];
    if (n < 3) return fmt::format("face {} has {} vertices (3 at least)", f, n);
    if (at + 1 + static_cast<std::size_t>(n) > faces.size())
      return fmt::format("its faces stream ends inside face {} of {}", f, faces[0]);
    for (std::int32_t k = 0; k < n; ++k) {
      const std::int32_t a = faces[at + 1 + static_cast<std::size_t>(k)];
      const std::int32_t b = faces[at + 1 + static_cast<std::size_t>((k + 1) % n)];
      if (a < 0 || a >= node_count) return fmt::format("face {} names a point that is not among the cell's points", f);
      if (a == b) return fmt::format("face {} repeats a vertex", f);
      ++edge_uses[{std::min(a, b), std::max(a, b)}];
    }
    at += 1 + static_cast<std::size_t>(n);
  }
  if (at != faces.size())
    return fmt::format("its faces stream has {} values after its {} faces", faces.size() - at, faces[0]);
  for (const auto& [edge, uses] : edge_uses)
    if (uses != 2)
      return fmt::format(
          "it is not closed: the edge between its points {} and {} belongs to {} face{} (a closed "
          "polyhedron's edges belong to exactly two)",
          point_ids[static_cast<std::size_t>(edge.first)], point_ids[static_cast<std::size_t>(edge.second)], uses,
          uses == 1 ? "" : "s");
  return {};
}

}  // namespace strata::mesh
