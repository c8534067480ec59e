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
  bool quadratic = false;  ///< more nodes than corners
  std::array<std::uint8_t, mesh::kMaxCellVertices> order{0, 1, 2, 3, 4, 5, 6, 7};  ///< VTK vertex k = node order[k]
  /// The VTK type of a quadratic element that readers tessellate (TETRA10 -> 24, HEX20 -> 25,
  /// HEX27 -> 29, WEDGE15 -> 26, PYRAMID13 -> 27, TRI6 -> 22, TRI7 -> 34, QUAD8/SHELL8 -> 23,
  /// QUAD9/SHELL9 -> 28, BAR3 -> 21); 0 for the others, which are read as their corners.
  std::uint8_t vtk_type = 0;
  /// VTK node k = Exodus node nodes_order[k] (of the vtk_type's node count). Exodus lists a
  /// HEX20's vertical mid-edge nodes before its top ones (VTK after), a HEX27's centre
  /// before its face centres (VTK after), its face centres bottom, top, -x, +x, -y, +y (VTK
  /// -x, +x, -y, +y, bottom, top), and a wedge's triangles the other way round.
  std::array<std::uint8_t, 27> nodes_order{};
};

/// A type name without its padding and trailing node count, in capitals ("hex20 " -> "HEX").
std::string type_stem(std::string_view type_name);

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
  std::int64_t nodes_per = 0;  ///< nodes per element
  std::int64_t first_cell = 0;  ///< index of its first cell in the mesh
};

struct Blocks {
  std::vector<Block> blocks;  ///< every element block, in file order
  CellArrays cells;
  std::vector<std::int32_t> object_id;  ///< per cell: its block's id
  std::vector<std::string> warnings;    ///< one per quadratic block
};

/// Reads every element block's connectivity, checking each node id against `node_count`.
/// At `subdivision` above 0, quadratic elements with a vtk_type come as cells of that VTK
/// code with all their nodes (for io/cell_tessellation.hpp); else as their corner cells.
Blocks read_blocks(const ExodusFile& file, std::int64_t node_count, int subdivision = 1);

}  // namespace strata::io::exodus
#endif
