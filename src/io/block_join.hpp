// Joining the leaves of a multiblock dataset (.vtm, or the parts of one .pvd step) into one
// unstructured mesh, as ParaView's Merge Blocks does: points and cells one block after the
// other (points that blocks share are not merged: blocks are separate datasets), with the
// point and cell fields every block has (same name, association and components; element
// types are made the first block's), a cell field `block_id` (the leaf each cell came from,
// 0-based in file order), and the first block's global fields. Structured leaves are made
// explicit for the join.
#pragma once

#include <vector>

#include "mesh/mesh.hpp"

namespace strata::io {

/// The name of the cell field that says which block each cell came from.
inline constexpr const char* kBlockIdField = "block_id";

/// One mesh from `blocks` (at least one).
mesh::Mesh join_blocks(const std::vector<mesh::Mesh>& blocks);

}  // namespace strata::io
