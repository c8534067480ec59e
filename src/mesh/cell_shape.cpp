#include "mesh/cell_shape.hpp"

namespace strata::mesh {
namespace {

using E = std::array<std::uint8_t, 2>;
using F = FaceTable;

F tri(std::uint8_t a, std::uint8_t b, std::uint8_t c) { return {3, {a, b, c, 0}}; }
F quad(std::uint8_t a, std::uint8_t b, std::uint8_t c, std::uint8_t d) { return {4, {a, b, c, d}}; }

std::array<ShapeInfo, kShapeCount> make_table() {
  std::array<ShapeInfo, kShapeCount> t{};
  t[0] = {CellShape::Vertex, "vertex", 0, 1, 0, 0, {}, {}, {Vec3d{0, 0, 0}}};
  t[1] = {CellShape::Line, "line", 1, 2, 1, 0, {E{0, 1}}, {}, {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}}};
  t[2] = {CellShape::Triangle,
          "triangle",
          2,
          3,
          3,
          0,
          {E{0, 1}, E{1, 2}, E{2, 0}},
          {},
          {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0, 1, 0}}};
  t[3] = {CellShape::Quad,
          "quad",
          2,
          4,
          4,
          0,
          {E{0, 1}, E{1, 2}, E{2, 3}, E{3, 0}},
          {},
          {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{1, 1, 0}, Vec3d{0, 1, 0}}};
  t[4] = {CellShape::Tetra,
          "tetra",
          3,
          4,
          6,
          4,
          {E{0, 1}, E{1, 2}, E{2, 0}, E{0, 3}, E{1, 3}, E{2, 3}},
          {tri(0, 1, 3), tri(1, 2, 3), tri(2, 0, 3), tri(0, 2, 1)},
          {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}}};
  t[5] = {CellShape::Hexahedron,
          "hexahedron",
          3,
          8,
          12,
          6,
          {E{0, 1}, E{1, 2}, E{3, 2}, E{0, 3}, E{4, 5}, E{5, 6}, E{7, 6}, E{4, 7}, E{0, 4}, E{1, 5}, E{3, 7},
           E{2, 6}},
          {quad(0, 4, 7, 3), quad(1, 2, 6, 5), quad(0, 1, 5, 4), quad(3, 7, 6, 2), quad(0, 3, 2, 1),
           quad(4, 5, 6, 7)},
          {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{1, 1, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}, Vec3d{1, 0, 1},
           Vec3d{1, 1, 1}, Vec3d{0, 1, 1}}};
  t[6] = {CellShape::Wedge,
          "wedge",
          3,
          6,
          9,
          5,
          {E{0, 1}, E{1, 2}, E{2, 0}, E{3, 4}, E{4, 5}, E{5, 3}, E{0, 3}, E{1, 4}, E{2, 5}},
          {tri(0, 1, 2), tri(3, 5, 4), quad(0, 3, 4, 1), quad(1, 4, 5, 2), quad(2, 5, 3, 0)},
          {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}, Vec3d{1, 0, 1}, Vec3d{0, 1, 1}}};
  t[7] = {CellShape::Pyramid,
          "pyramid",
          3,
          5,
          8,
          5,
          {E{0, 1}, E{1, 2}, E{2, 3}, E{3, 0}, E{0, 4}, E{1, 4}, E{2, 4}, E{3, 4}},
          {quad(0, 3, 2, 1), tri(0, 1, 4), tri(1, 2, 4), tri(2, 3, 4), tri(3, 0, 4)},
          {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{1, 1, 0}, Vec3d{0, 1, 0}, Vec3d{0.5, 0.5, 1}}};
  t[8] = {CellShape::Octahedron,
          "octahedron",
          3,
          6,
          12,
          8,
          {E{0, 1}, E{1, 2}, E{2, 3}, E{3, 0}, E{0, 5}, E{1, 5}, E{2, 5}, E{3, 5}, E{0, 4}, E{1, 4}, E{2, 4},
           E{3, 4}},
          {tri(0, 1, 5), tri(1, 2, 5), tri(2, 3, 5), tri(3, 0, 5), tri(1, 0, 4), tri(2, 1, 4), tri(3, 2, 4),
           tri(0, 3, 4)},
          {Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{-1, 0, 0}, Vec3d{0, -1, 0}, Vec3d{0, 0, -1}, Vec3d{0, 0, 1}}};
  return t;
}

const std::array<ShapeInfo, kShapeCount>& table() {
  static const auto t = make_table();
  return t;
}

int table_index(CellShape shape) {
  switch (shape) {
    case CellShape::Vertex: return 0;
    case CellShape::Line: return 1;
    case CellShape::Triangle: return 2;
    case CellShape::Quad: return 3;
    case CellShape::Tetra: return 4;
    case CellShape::Hexahedron: return 5;
    case CellShape::Wedge: return 6;
    case CellShape::Pyramid: return 7;
    case CellShape::Octahedron: return 8;
  }
  return -1;
}

}  // namespace

const ShapeInfo& shape_info(CellShape shape) { return table()[table_index(shape)]; }

bool is_valid_shape(std::uint8_t code) { return table_index(static_cast<CellShape>(code)) >= 0; }

std::optional<CellShape> shape_from_name(std::string_view name) {
  for (const auto& info : table())
    if (info.name == name) return info.shape;
  return std::nullopt;
}

const std::array<CellShape, kShapeCount>& all_shapes() {
  static const std::array<CellShape, kShapeCount> shapes = {
      CellShape::Vertex, CellShape::Line,       CellShape::Triangle, CellShape::Quad,      CellShape::Tetra,
      CellShape::Pyramid, CellShape::Wedge, CellShape::Hexahedron, CellShape::Octahedron};
  return shapes;
}

}  // namespace strata::mesh
