// Exodus node sets and side sets as cells of their own, as ParaView's Exodus reader shows them:
// a node set becomes a vertex on each of its nodes, a side set the faces (edges, for 2D
// elements) of the elements it names, in Exodus' side numbering for each element type.
//
// Exodus numbers an element's sides from 1 (the Exodus II API, "side set node ordering"):
//   HEX      1: 1 2 6 5   2: 2 3 7 6   3: 3 4 8 7   4: 1 5 8 4   5: 1 4 3 2   6: 5 6 7 8
//   TETRA    1: 1 2 4     2: 2 3 4     3: 1 4 3     4: 1 3 2
//   WEDGE    1: 1 2 5 4   2: 2 3 6 5   3: 1 4 6 3   4: 1 3 2     5: 4 5 6
//   PYRAMID  1: 1 2 5     2: 2 3 5     3: 3 4 5     4: 1 5 4     5: 1 4 3 2
//   QUAD     1: 1 2   2: 2 3   3: 3 4   4: 4 1                       (edges)
//   TRI      1: 1 2   2: 2 3   3: 3 1                                (edges, in a 2D file)
//   SHELL    1: 1 2 3 4   2: 1 4 3 2   3-6: the edges 1 2, 2 3, 3 4, 4 1
//   TRISHELL 1: 1 2 3     2: 1 3 2     3-5: the edges 1 2, 2 3, 3 1  (and TRI in a 3D file)
//   BAR/BEAM/TRUSS  1: 1 2   2: 2 1;   SPHERE  1: 1
// Quadratic elements' sides are their corner faces (the mid-side nodes are left out).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/cell_shape.hpp"

namespace strata::io::exodus {

/// One side of an element: its shape (vertex, line, triangle or quad) and its corners as
/// 0-based indices into the element's nodes (Exodus' numbering).
struct ElementSide {
  mesh::CellShape shape;
  int count = 0;
  std::array<std::uint8_t, 4> nodes{};
};

/// How many sides an element of `type_name` has in a file of `dimension`, or 0 for a type
/// strata does not read.
int side_count(std::string_view type_name, int dimension);
/// Side `side` (1-based) of such an element; nullopt when it has no such side.
std::optional<ElementSide> element_side(std::string_view type_name, int dimension, int side);

}  // namespace strata::io::exodus

#if STRATA_EXODUS
#include "io/cell_arrays.hpp"
#include "io/exodus_blocks.hpp"
#include "io/exodus_file.hpp"
#include "io/read_options.hpp"

namespace strata::io::exodus {

/// A node set or side set as the file declares it.
struct SetInfo {
  ex_entity_type type = EX_NODE_SET;  ///< EX_NODE_SET or EX_SIDE_SET
  std::int64_t id = 0;
  std::string name;          ///< empty when the file names none
  std::int64_t entries = 0;  ///< nodes, or element sides
};

/// "node set" or "side set".
const char* set_kind(ex_entity_type type);
/// "node set 4 ('inlet')", or "node set 4" without a name: how messages name a set.
std::string set_label(const SetInfo& set);

/// The node sets and side sets of the file, node sets first, each in file order.
std::vector<SetInfo> list_sets(const ExodusFile& file);

/// The cells of the sets `options` asks for (side sets, then node sets, each in file order),
/// with their set's id and Exodus' entity type code (EX_SIDE_SET 3, EX_NODE_SET 2) per cell.
struct SetCells {
  CellArrays cells;
  std::vector<std::int32_t> object_id;
  std::vector<std::int32_t> object_type;
};

/// Reads the selected sets over `blocks` (read_blocks' result) and `node_count` nodes. Throws
/// strata::Error naming the file, the set and the entry for a node id, element number or side
/// out of range, and for a selection naming no set of the file.
SetCells read_sets(const ExodusFile& file, const ReadOptions& options, const Blocks& blocks, std::int64_t node_count,
                   int dimension);

}  // namespace strata::io::exodus
#endif
