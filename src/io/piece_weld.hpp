// Points that the pieces of a multi-piece file share.
//
// A file split into pieces (a .pvtu, say) repeats every point on the wall between two
// pieces, once in each. Read as one mesh, those copies would make the walls look like
// boundary to every filter and count them twice in integrals, so a point of a piece with
// exactly the coordinates of a point of an earlier piece becomes that point (the first
// copy is kept, with its field values). Points repeated within one piece stay as they are:
// a solver may mean them (a crack, a discontinuous field).
#pragma once

#include <cstddef>
#include <span>

#include "mesh/mesh.hpp"

namespace strata::io {

/// `joined` holds the pieces' points one after the other: piece p owns the points
/// [starts[p], starts[p + 1]). Returns it with the shared points merged, or as it is when
/// the pieces share none. Point fields follow the points; cell fields are unchanged.
mesh::Mesh weld_piece_points(mesh::Mesh joined, std::span<const std::size_t> starts);

}  // namespace strata::io
