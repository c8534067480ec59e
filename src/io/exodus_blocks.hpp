// Exodus element blocks: element type names mapped to strata's (VTK's) shapes, and the
// blocks' connectivity gathered into one set of cells.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/cell_arrays.hpp"
#include "mesh/cell_shape.hpp"

namespace strata::io::exodus {

/// An element type as a block declares it: the linear shape, how many of the element's nodes
/// are its corners (always the first ones) and their order. Exodus numbers the corners as VTK
/// does for every shape but the wedge, whose first triangle Exodus orients towards the second
/// (VTK away from it): VTK's wedge is Exodus' nodes 1 3 2 4 6 5.
struct ElementType {
  mesh::CellShape shape;
  int corners = 0;         ///< vertex_count(shape)
  bool quadratic = false;  ///< more nodes than corners: read as the linear corner cell
  std::array<std::uint8_t, mesh::kMaxCellVertices> order{0, 1, 2, 3, 4, 5, 6, 7};  ///< VTK vertex k = node order[k]
};

/// The type of a block of `type_name` (case-insensitive: TRI3, TRIANGLE, QUAD4, SHELL4, HEX8,
/// TETRA10, BEAM2, SPHERE, ...) with `nodes_per_element` nodes; nullopt for types strata does
/// not read or node counts that do not fit the type.
std::optional<ElementType> element_type(std::string_view type_name, std::int64_t nodes_per_element);

}  // namespace strata::io::exodus

#if STRATA_EXODUS
#include "io/exodus_file.hpp"

namespace strata::io::exodus {

struct Block {
  std::int64_t id = 0;
  std::string type_name;       ///< as the file spells it
  std::int64_t elements = 0;   ///< in this block
  std::int64_t first_cell = 0;  ///< index of its first cell in the mesh
};

struct Blocks {
  std::vector<Block> blocks;  ///< every element block, in file order
  CellArrays cells;
  std::vector<std::int32_t> object_id;  ///< per cell: its block's id
  std::vector<std::string> warnings;    ///< one per quadratic block
};

/// Reads every element block's connectivity, checking each node id against `node_count`.
Blocks read_blocks(const ExodusFile& file, std::int64_t node_count);

}  // namespace strata::io::exodus
#endif
