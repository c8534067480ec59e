#include "io/legacy_vtk_cells.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "io/legacy_vtk_values.hpp"
#include "mesh/nonlinear_cells.hpp"

namespace strata::io::legacy {
namespace {

using mesh::CellShape;

constexpr int kVtkPixel = 8;
constexpr int kVtkVoxel = 11;

// Names of VTK cell types strata has no shape for, for the error message.
std::string_view vtk_type_name(std::int64_t type) {
  switch (type) {
    case 0:
      return "empty cell";
    case 2:
      return "poly-vertex";
    case 4:
      return "poly-line";
    case 6:
      return "triangle strip";
    case 7:
      return "polygon";
    case 15:
      return "pentagonal prism";
    case 16:
      return "hexagonal prism";
    case 21:
      return "quadratic edge";
    case 22:
      return "quadratic triangle";
    case 23:
      return "quadratic quad";
    case 24:
      return "quadratic tetra";
    case 25:
      return "quadratic hexahedron";
    case 26:
      return "quadratic wedge";
    case 27:
      return "quadratic pyramid";
    case 42:
      return "polyhedron";
    case 74:
      return "Lagrange pyramid, which VTK 9.1 has no class for";
    case 75: case 76: case 77: case 78: case 79: case 80:
      return "Bezier cell";
    default:
      return "unknown";
  }
}

void check_id(HybridInput& in, std::int64_t id, std::uint64_t point_count, std::uint64_t cell, std::size_t pos) {
  if (id < 0 || static_cast<std::uint64_t>(id) >= point_count)
    in.error_at(pos, "cell {} refers to point {}, but there are {} points", cell, id, point_count);
}

// CELLS n size, then per cell: its vertex count and its ids (int32 in binary files).
void read_classic(HybridInput& in, std::uint64_t n, std::uint64_t size, std::uint64_t point_count, CellArrays& cells) {
  if (n > size) in.error("CELLS {} {}: {} cells cannot fit in {} values", n, size, n, size);
  in.check_count(size, in.binary() ? 4 : 2, "CELLS");
  cells.offsets.reserve(n + 1);
  cells.connectivity.reserve(size - n);
  std::uint64_t left_in_cell = 0;  // ids still to come for the current cell
  for_each_value(in, *find_value_type("int"), size, "CELLS", [&](std::uint64_t, std::int32_t v, std::size_t pos) {
    if (left_in_cell > 0) {
      check_id(in, v, point_count, cells.offsets.size() - 2, pos);
      cells.connectivity.push_back(v);
      --left_in_cell;
      return;
    }
    if (cells.offsets.size() > n) in.error_at(pos, "CELLS holds more than the {} cells it announced", n);
    if (v < 0) in.error_at(pos, "cell {} has a negative vertex count {}", cells.offsets.size() - 1, v);
    left_in_cell = static_cast<std::uint64_t>(v);
    cells.offsets.push_back(cells.offsets.back() + v);
    if (static_cast<std::uint64_t>(cells.offsets.back()) > size - n)
      in.error_at(pos, "cell {} has {} vertices, more than CELLS {} {} leaves room for", cells.offsets.size() - 2, v, n,
                  size);
  });
  if (left_in_cell > 0 || cells.offsets.size() != n + 1)
    in.error("CELLS {} {} ends inside cell {} (the counts do not add up)", n, size, cells.offsets.size() - 2);
}

// Reads "KEYWORD type" and moves to the array's values.
ValueType array_header(HybridInput& in, std::string_view keyword) {
  const std::size_t pos = in.token_start();
  if (!keyword_equals(in.token(), keyword)) in.error_at(pos, "expected {} in the VTK 5.1 CELLS layout", keyword);
  const ValueType type = read_value_type(in, keyword);
  if (!dtype_is_integer(type.stored) || type.bit || type.string)
    in.error_at(pos, "{} must hold integers, not {}", keyword, type.name);
  start_binary_block(in);
  return type;
}

// CELLS offsets connectivity, then OFFSETS type + values and CONNECTIVITY type + values.
void read_offsets_layout(HybridInput& in, std::uint64_t n_offsets, std::uint64_t n_ids, std::uint64_t point_count,
                         CellArrays& cells) {
  // Before reserving: each value takes a byte at least (two in ASCII).
  in.check_count(n_offsets, in.binary() ? 1 : 2, "CELLS offsets");
  in.check_count(n_ids, in.binary() ? 1 : 2, "CELLS ids");
  const ValueType offset_type = array_header(in, "OFFSETS");
  cells.offsets.clear();
  cells.offsets.reserve(n_offsets);
  for_each_value(in, offset_type, n_offsets, "OFFSETS", [&](std::uint64_t i, auto v, std::size_t pos) {
    const auto offset = static_cast<std::int64_t>(v);
    if (i == 0 && offset != 0) in.error_at(pos, "OFFSETS must start at 0, not {}", offset);
    if (i > 0 && offset < cells.offsets.back())
      in.error_at(pos, "OFFSETS must not decrease ({} after {})", offset, cells.offsets.back());
    if (static_cast<std::uint64_t>(v) > n_ids) in.error_at(pos, "offset {} is past the {} ids of CELLS", offset, n_ids);
    if (i + 1 == n_offsets && static_cast<std::uint64_t>(v) != n_ids)
      in.error_at(pos, "OFFSETS must end at {} (the ids of CELLS), not {}", n_ids, offset);
    cells.offsets.push_back(offset);
  });
  if (n_offsets == 0 && n_ids != 0) in.error("CELLS 0 {} has ids but no offsets", n_ids);
  if (n_offsets == 0) cells.offsets.push_back(0);
  skip_metadata(in, 1);
  const ValueType id_type = array_header(in, "CONNECTIVITY");
  cells.connectivity.reserve(n_ids);
  std::uint64_t cell = 0;
  for_each_value(in, id_type, n_ids, "CONNECTIVITY", [&](std::uint64_t i, auto v, std::size_t pos) {
    while (static_cast<std::uint64_t>(cells.offsets[cell + 1]) <= i) ++cell;
    const auto id = static_cast<std::int64_t>(v);  // huge unsigned ids wrap negative and fail below
    check_id(in, id, point_count, cell, pos);
    cells.connectivity.push_back(id);
  });
  skip_metadata(in, 1);
}

// Pixels and voxels are quads and hexahedra whose vertices go in raster order.
void reorder_raster(CellArrays& cells, std::size_t cell, bool voxel) {
  auto* ids = cells.connectivity.data() + cells.offsets[cell];
  std::swap(ids[2], ids[3]);
  if (voxel) std::swap(ids[6], ids[7]);
}

}  // namespace

void read_cells(HybridInput& in, std::uint64_t point_count, CellArrays& cells) {
  if (cells.offsets.size() > 1 || !cells.connectivity.empty()) in.error("a second CELLS section");
  const auto first = in.number<std::uint64_t>("the cell count of CELLS");
  const auto second = in.number<std::uint64_t>("the size of CELLS");
  start_binary_block(in);
  if (keyword_equals(in.peek_token(), "OFFSETS")) {
    read_offsets_layout(in, first, second, point_count, cells);
  } else {
    read_classic(in, first, second, point_count, cells);
    skip_metadata(in, 1);
  }
}

void read_cell_types(HybridInput& in, CellArrays& cells) {
  const std::size_t count_pos = in.token_start();
  const auto n = in.number<std::uint64_t>("the count of CELL_TYPES");
  const std::uint64_t expected = cells.offsets.size() - 1;
  if (n != expected) in.error_at(count_pos, "CELL_TYPES {} does not match the {} cells of CELLS", n, expected);
  if (!cells.shapes.empty()) in.error_at(count_pos, "a second CELL_TYPES section");
  start_binary_block(in);
  cells.shapes.reserve(n);
  for_each_value(
      in, *find_value_type("int"), n, "CELL_TYPES", [&](std::uint64_t i, std::int32_t type, std::size_t pos) {
        const bool raster = type == kVtkPixel || type == kVtkVoxel;
        // Nonlinear cells and prisms keep their VTK code: the reader tessellates them once
        // the fields are read (legacy polyhedra store their faces in CELLS: not read).
        const mesh::NonlinearType* nonlinear = type > 0 && type < 256 && type != mesh::kVtkPolyhedron
                                                   ? mesh::nonlinear_type(static_cast<std::uint8_t>(type))
                                                   : nullptr;
        if (nonlinear) {
          const std::int64_t nodes = cells.offsets[i + 1] - cells.offsets[i];
          if (nonlinear->nodes > 0 && nodes != nonlinear->nodes)  // (a Lagrange cell's count: by its order, checked later)
            in.error_at(pos, "cell {} is a {} but has {} point ids (a {} has {})", i, nonlinear->name, nodes,
                        nonlinear->name, nonlinear->nodes);
          cells.shapes.push_back(static_cast<std::uint8_t>(type));
          return;
        }
        const auto shape = type == kVtkPixel   ? CellShape::Quad
                           : type == kVtkVoxel ? CellShape::Hexahedron
                                               : static_cast<CellShape>(type);
        if (type < 0 || type > 255 || (!raster && !mesh::is_valid_shape(static_cast<std::uint8_t>(type))) ||
            shape == CellShape::Octahedron)
          in.error_at(pos, "cell {} has VTK cell type {} ({}), which strata does not support", i, type,
                      vtk_type_name(type));
        const std::int64_t vertices = cells.offsets[i + 1] - cells.offsets[i];
        if (vertices != mesh::vertex_count(shape))
          in.error_at(pos, "cell {} is a {} but has {} point ids (a {} has {})", i, mesh::shape_info(shape).name,
                      vertices, mesh::shape_info(shape).name, mesh::vertex_count(shape));
        if (raster) reorder_raster(cells, i, type == kVtkVoxel);
        cells.shapes.push_back(static_cast<std::uint8_t>(shape));
      });
  skip_metadata(in, 1);
}

}  // namespace strata::io::legacy
