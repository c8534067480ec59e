// Joining the pieces of a multi-piece VTK file into one mesh.
//
// Point ids of each piece are offset by the points of the pieces before it, and the points
// that pieces share are then merged (piece_weld.hpp): every command sees one mesh, whatever
// the file is split into. Point and cell fields are concatenated and must be present, with
// the same element type and components, in every piece that has points or cells. Pieces
// with neither are skipped.
#pragma once

#include <vector>

#include "core/error.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

struct MeshPiece {
  mesh::UnstructuredMesh cells;
  std::vector<mesh::Field> fields;  ///< point and cell fields of this piece
  SourceLocation where;             ///< the <Piece> element, for messages
};

/// One mesh from verified pieces (at least one).
mesh::Mesh merge_pieces(std::vector<MeshPiece> pieces);

}  // namespace strata::io
