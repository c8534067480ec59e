// Distributing a mesh over the ranks: each rank's piece of cells with the bookkeeping that
// distributed filters need (global ids, and which faces and points lie on the interface
// with other ranks).
//
// Three ways in:
//  - scatter_mesh: the root holds the whole mesh and a partition, every rank gets its piece;
//  - adopt_local_cells: every rank already holds its cells (pieces of a .pvtu, or the
//    simulation's own partition, which is kept: no cell moves) and only the global ids and
//    the interface are worked out, matching points by exact coordinates;
//  - identify_in_place: the same, for cells that must stay as they are (a solver's arrays);
//  - migrate (migrate.hpp): pieces move to a new partition.
// The pieces are unstructured meshes whatever the input was (a shell grid's piece is a mesh
// of wedges). Local cells and local points keep the global order, so a filter that orders
// its output by point or cell id orders it as it would on one rank.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.hpp"
#include "parallel/communicator.hpp"
#include "parallel/partition.hpp"

namespace strata::parallel {

struct LocalPiece {
  mesh::Mesh mesh;                             ///< this rank's cells (unstructured), with all point and cell fields
  std::vector<std::int64_t> global_cells;      ///< ascending: local cells keep the global order
  std::vector<std::int64_t> global_points;     ///< ascending (but see identify_in_place): local points keep the global order
  std::vector<std::uint8_t> interface_faces;   ///< per local cell: bit f = face f is shared with another rank's cell
  std::vector<std::uint8_t> interface_points;  ///< per local point: 1 if a cell on another rank uses it
};

/// The piece of `part` (serial: the whole mesh is here).
LocalPiece extract_piece(const mesh::Mesh& global, const Partition& partition, int part);

/// Every part's piece at once (one pass over the topology instead of one per part).
std::vector<LocalPiece> extract_pieces(const mesh::Mesh& global, const Partition& partition);

/// Root holds the whole mesh and its partition (others pass nullptr); every rank gets its
/// piece. The partition must have as many parts as there are ranks. Collective; an error on
/// the root (a partition that does not fit) is thrown on every rank as RemoteError.
LocalPiece scatter_mesh(const Communicator& comm, const mesh::Mesh* global, const Partition* partition);

/// Each rank already holds its cells; none moves. Global cell ids number the ranks' cells in
/// rank order; points at the same exact coordinates are one global point (pieces duplicate
/// the points on their interfaces), numbered in order of the lowest rank that has them.
/// The piece's points are those of `local` merged by coordinates and sorted by global id.
LocalPiece adopt_local_cells(const Communicator& comm, mesh::Mesh local);

/// As adopt_local_cells, but `local` is kept as it is — its arrays shared, not copied, its
/// points in their own order (a solver's published mesh, read in place): global_points and
/// interface_points are per point of `local`, so they need not ascend, and points that
/// coincide on one rank share a global id. Collective.
LocalPiece identify_in_place(const Communicator& comm, mesh::Mesh local);

/// Fills interface_faces and interface_points of pieces whose global ids are set, by
/// matching points by global id and faces by their sorted global point ids across ranks.
/// Collective.
void find_interfaces(const Communicator& comm, LocalPiece& piece);

}  // namespace strata::parallel
