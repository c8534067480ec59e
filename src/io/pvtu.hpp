// ParaView's parallel UnstructuredGrid files (.pvtu): an index naming one .vtu piece per
// rank, with the point type and the point and cell arrays every piece carries.
//
// The io layer knows nothing of MPI: the parallel layer decides which rank reads or writes
// which piece and calls these functions. Reading: read_pvtu_index once, then each rank
// read_pvtu_piece for its pieces (or read_pvtu for all of them merged). Writing: each rank
// write_pvtu_piece(mesh, path, rank, ...) and one rank write_pvtu_index. write_pvtu does
// both for pieces held in one process.
//
// Layout (ParaView's): OUT.pvtu lists OUT/OUT_0.vtu, OUT/OUT_1.vtu, ... relative to itself.
// Errors name the .pvtu (line and byte of the element where known) and, for a piece, its
// number and file: "data.pvtu:7: byte 312: piece 2 (data/data_2.vtu): ...".
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/read_options.hpp"
#include "io/vtu_writer.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

/// A <PDataArray> declaration: what every piece's array of that name must be.
struct PvtuArray {
  std::string name;
  std::string type;    ///< VTK's name of the element type: "Float32", "Int64", "String", ...
  int components = 1;  ///< NumberOfComponents
};

struct PvtuPiece {
  std::string source;    ///< the Source attribute as the .pvtu has it
  std::string path;      ///< source resolved against the .pvtu's folder (absolute sources kept)
  SourceLocation where;  ///< the <Piece> element in the .pvtu
};

struct PvtuIndex {
  std::string path;                     ///< the .pvtu file
  std::string points_type;              ///< type of the <PPoints> array; empty when undeclared
  std::vector<PvtuArray> point_arrays;  ///< <PPointData>
  std::vector<PvtuArray> cell_arrays;   ///< <PCellData>
  std::vector<PvtuPiece> pieces;        ///< in file order (piece i is the i-th <Piece>)
  std::vector<mesh::Field> field_data;  ///< the .pvtu's own <FieldData> (VTK writes it there too)
};

/// Parses the .pvtu at `path` (the pieces are not opened). Throws strata::Error for bad XML,
/// a file that is not VTKFile type="PUnstructuredGrid", no <Piece>, a <Piece> without Source
/// and malformed <PDataArray>s.
PvtuIndex read_pvtu_index(const std::string& path);

/// Reads piece `piece` and checks that it carries every declared point and cell array with
/// the declared type and components, and points of the declared type (pieces without points
/// are not checked for it). Arrays the .pvtu does not declare are dropped, as VTK's reader
/// does. Global fields: the .pvtu's FieldData, or the piece's when the .pvtu has none.
/// String arrays are not read (as in read_vtu).
mesh::Mesh read_pvtu_piece(const PvtuIndex& index, std::size_t piece, const ReadOptions& options = {});

/// Every piece, merged into one mesh in piece order (point ids offset, fields concatenated;
/// global fields as read_pvtu_piece gives them, from the first piece that has any).
mesh::Mesh read_pvtu(const std::string& path, const ReadOptions& options = {});

/// Pieces [first, last) merged the same way (a rank's share of a .pvtu). No pieces gives a
/// mesh with no points or cells that still carries every declared array (empty), so that a
/// rank with nothing to read has the fields the others have.
mesh::Mesh read_pvtu_pieces(const PvtuIndex& index, std::size_t first, std::size_t last,
                            const ReadOptions& options = {});

/// Where piece `piece` of `pvtu_path` goes: "dir/OUT.pvtu", 2 -> "dir/OUT/OUT_2.vtu".
std::string pvtu_piece_path(const std::string& pvtu_path, int piece);

/// Writes `mesh` as piece `piece` of `pvtu_path` (at pvtu_piece_path), creating the folder.
/// Safe to call from every rank at once.
void write_pvtu_piece(const mesh::Mesh& mesh, const std::string& pvtu_path, int piece,
                      const VtuWriteOptions& options = {});

/// Writes the index: `piece_files` are the paths the pieces were written to (as opened from
/// here, e.g. pvtu_piece_path(path, i)); the .pvtu lists them relative to its own folder. The
/// point type and the PPointData / PCellData declarations are `prototype`'s, which must have
/// the fields every piece has (any piece will do).
void write_pvtu_index(const std::string& path, const std::vector<std::string>& piece_files,
                      const mesh::Mesh& prototype);

/// Writes every piece (pieces[i] as piece i; pieces with no cells are valid pieces) and the
/// index. The pieces must have the same point and cell fields, and the same point type where
/// they have points.
void write_pvtu(const std::vector<mesh::Mesh>& pieces, const std::string& path, const VtuWriteOptions& options = {});

}  // namespace strata::io
