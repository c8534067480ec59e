#include "io/exodus_blocks.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <limits>

#include <fmt/format.h>

namespace strata::io::exodus {
namespace {

struct TypeName {
  std::string_view stem;  ///< the name without its trailing node count
  mesh::CellShape shape;
  std::array<int, 4> quadratic_nodes;  ///< node counts of the shape's higher-order forms (0: none)
};

// Exodus' type names (and the aliases codes write) by stem: "HEX20" is stem HEX, 20 nodes.
// The node count that decides linear or quadratic is the block's, not the name's digits.
constexpr std::array kTypeNames{
    TypeName{"TRI", mesh::CellShape::Triangle, {6, 7, 0, 0}},
    TypeName{"TRIANGLE", mesh::CellShape::Triangle, {6, 7, 0, 0}},
    TypeName{"TRISHELL", mesh::CellShape::Triangle, {6, 7, 0, 0}},
    TypeName{"QUAD", mesh::CellShape::Quad, {8, 9, 0, 0}},
    TypeName{"SHELL", mesh::CellShape::Quad, {8, 9, 0, 0}},
    TypeName{"TETRA", mesh::CellShape::Tetra, {8, 10, 11, 14}},
    TypeName{"TET", mesh::CellShape::Tetra, {8, 10, 11, 14}},
    TypeName{"HEX", mesh::CellShape::Hexahedron, {9, 20, 27, 0}},
    TypeName{"HEXAHEDRON", mesh::CellShape::Hexahedron, {9, 20, 27, 0}},
    TypeName{"WEDGE", mesh::CellShape::Wedge, {15, 16, 18, 21}},
    TypeName{"PYRAMID", mesh::CellShape::Pyramid, {13, 14, 18, 19}},
    TypeName{"BAR", mesh::CellShape::Line, {3, 0, 0, 0}},
    TypeName{"BEAM", mesh::CellShape::Line, {3, 0, 0, 0}},
    TypeName{"TRUSS", mesh::CellShape::Line, {3, 0, 0, 0}},
    TypeName{"SPHERE", mesh::CellShape::Vertex, {0, 0, 0, 0}},
    TypeName{"CIRCLE", mesh::CellShape::Vertex, {0, 0, 0, 0}},
};

struct QuadraticForm {
  mesh::CellShape shape;
  int nodes;
  std::uint8_t vtk_type;
  std::array<std::uint8_t, 27> order;
};

constexpr std::array<std::uint8_t, 27> identity_order() {
  std::array<std::uint8_t, 27> order{};
  for (std::uint8_t k = 0; k < 27; ++k) order[k] = k;
  return order;
}

// Exodus' node numbering against VTK's (see ElementType::nodes_order).
constexpr std::array kQuadraticForms{
    QuadraticForm{mesh::CellShape::Line, 3, 21, identity_order()},
    QuadraticForm{mesh::CellShape::Triangle, 6, 22, identity_order()},
    QuadraticForm{mesh::CellShape::Triangle, 7, 34, identity_order()},
    QuadraticForm{mesh::CellShape::Quad, 8, 23, identity_order()},
    QuadraticForm{mesh::CellShape::Quad, 9, 28, identity_order()},
    QuadraticForm{mesh::CellShape::Tetra, 10, 24, identity_order()},
    QuadraticForm{mesh::CellShape::Pyramid, 13, 27, identity_order()},
    QuadraticForm{mesh::CellShape::Wedge, 15, 26, {0, 2, 1, 3, 5, 4, 8, 7, 6, 14, 13, 12, 9, 11, 10}},
    QuadraticForm{
        mesh::CellShape::Hexahedron, 20, 25, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 16, 17, 18, 19, 12, 13, 14, 15}},
    QuadraticForm{mesh::CellShape::Hexahedron, 27, 29, {0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 16, 17,
                                                        18, 19, 12, 13, 14, 15, 23, 24, 25, 26, 21, 22, 20}},
};

}  // namespace

std::string type_stem(std::string_view type_name) {
  std::string name;
  for (char c : type_name) {
    if (c == ' ' || c == '\0') break;  // (names are blank- or NUL-padded)
    name.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
  }
  while (!name.empty() && std::isdigit(static_cast<unsigned char>(name.back()))) name.pop_back();
  return name;
}

std::optional<ElementType> element_type(std::string_view type_name, std::int64_t nodes_per_element) {
  const std::string name = type_stem(type_name);
  for (const TypeName& entry : kTypeNames) {
    if (entry.stem != name) continue;
    ElementType type{entry.shape, mesh::vertex_count(entry.shape)};
    if (entry.shape == mesh::CellShape::Wedge) type.order = {0, 2, 1, 3, 5, 4, 6, 7};
    if (nodes_per_element == type.corners) return type;
    type.quadratic = true;
    for (const QuadraticForm& form : kQuadraticForms)
      if (form.shape == entry.shape && form.nodes == nodes_per_element) {
        type.vtk_type = form.vtk_type;
        type.nodes_order = form.order;
      }
    for (int n : entry.quadratic_nodes) {
      if (n != 0 && nodes_per_element == n) return type;
    }
    return std::nullopt;
  }
  return std::nullopt;
}

#if STRATA_EXODUS
Blocks read_blocks(const ExodusFile& file, std::int64_t node_count, int subdivision) {
  Blocks out;
  const std::int64_t block_count = file.inquire(EX_INQ_ELEM_BLK, "the number of element blocks");
  if (block_count < 0 || block_count > std::numeric_limits<int>::max())
    fail("{}: the file declares {} element blocks", file.path(), block_count);
  file.check_count(block_count, 4, "the element block count");
  std::vector<std::int64_t> ids(static_cast<std::size_t>(block_count));
  if (block_count > 0) file.check(ex_get_ids(file.id(), EX_ELEM_BLOCK, ids.data()), "reading the element block ids");

  std::vector<std::int64_t> connectivity;
  for (std::size_t b = 0; b < ids.size(); ++b) {
    const std::int64_t id = ids[b];
    std::vector<char> type_buffer(static_cast<std::size_t>(std::max(file.name_length(), 32)) + 1, '\0');
    std::int64_t elements = 0, nodes_per = 0, edges_per = 0, faces_per = 0, attributes = 0;
    file.check(ex_get_block(file.id(), EX_ELEM_BLOCK, id, type_buffer.data(), &elements, &nodes_per, &edges_per,
                            &faces_per, &attributes),
               fmt::format("reading element block {} (the {} of {})", id, b + 1, ids.size()));
    const std::string type_name(type_buffer.data());
    const std::string where = fmt::format("element block {} ({})", id, type_name);
    if (elements < 0 || nodes_per < 0) fail("{}: {} declares {} elements of {} nodes", file.path(), where, elements, nodes_per);
    if (elements == 0) continue;  // an empty block: nothing to draw
    const std::optional<ElementType> type = element_type(type_name, nodes_per);
    if (!type)
      fail("{}: {}: element type '{}' with {} nodes is not one strata reads (TRI, QUAD, SHELL, TETRA, HEX, "
           "WEDGE, PYRAMID, BAR/BEAM/TRUSS, SPHERE and their quadratic forms)",
           file.path(), where, type_name, nodes_per);
    if (elements > std::numeric_limits<std::int32_t>::max() || nodes_per > 64)
      fail("{}: {} declares {} elements of {} nodes", file.path(), where, elements, nodes_per);
    file.check_count(elements * nodes_per, 4, where + "'s connectivity");
    connectivity.assign(static_cast<std::size_t>(elements * nodes_per), 0);
    file.check(ex_get_conn(file.id(), EX_ELEM_BLOCK, id, connectivity.data(), nullptr, nullptr),
               "reading the connectivity of " + where);
    const bool tessellated = type->vtk_type != 0 && subdivision > 0;
    if (type->quadratic && !tessellated)
      out.warnings.push_back(fmt::format("{}: {} has {}-node elements: read as linear {}s (their corners), so "
                                         "curved edges are drawn straight",
                                         file.path(), where, nodes_per, mesh::shape_info(type->shape).name));

    out.blocks.push_back(Block{id, type_name, elements, nodes_per, static_cast<std::int64_t>(out.cells.size())});
    const std::int32_t object_id = static_cast<std::int32_t>(
        std::clamp<std::int64_t>(id, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()));
    std::array<std::int64_t, 27> corners{};
    const int count = tessellated ? static_cast<int>(nodes_per) : type->corners;
    // Room for the block at once: growing by doubling copied the cells over and over.
    const auto n = static_cast<std::size_t>(elements);
    out.cells.shapes.reserve(out.cells.shapes.size() + n);
    out.cells.offsets.reserve(out.cells.offsets.size() + n);
    out.cells.connectivity.reserve(out.cells.connectivity.size() + n * static_cast<std::size_t>(count));
    out.object_id.reserve(out.object_id.size() + n);
    for (std::int64_t e = 0; e < elements; ++e) {
      const std::int64_t* nodes = connectivity.data() + e * nodes_per;
      for (int k = 0; k < count; ++k) {
        const int local =
            tessellated ? type->nodes_order[static_cast<std::size_t>(k)] : type->order[static_cast<std::size_t>(k)];
        const std::int64_t node = nodes[local];
        if (node < 1 || node > node_count)
          fail("{}: {}, element {} (1-based in the block), node {}: node id {} is outside 1..{}", file.path(), where,
               e + 1, local + 1, node, node_count);
        corners[static_cast<std::size_t>(k)] = node - 1;
      }
      const std::span<const std::int64_t> cell_nodes(corners.data(), static_cast<std::size_t>(count));
      if (tessellated)
        out.cells.add_vtk(type->vtk_type, cell_nodes);
      else
        out.cells.add(type->shape, cell_nodes);
      out.object_id.push_back(object_id);
    }
  }
  return out;
}
#endif

}  // namespace strata::io::exodus
