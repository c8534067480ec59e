// Migration: moving a distributed mesh's cells, with their points and fields, to the ranks a
// new partition assigns them (after partition_distributed, or to rebalance).
#pragma once

#include "parallel/distribute.hpp"
#include "parallel/partition.hpp"

namespace strata::parallel {

/// `partition.part` has one entry per local cell of `piece` (the new owner rank) and
/// `partition.parts` must equal the rank count. Each rank sends every destination one
/// message (the cells for it with the points they use, their fields and global ids) in one
/// alltoall; the received cells are ordered by global cell id and their points merged and
/// ordered by global point id, and the interfaces are found anew. Collective; global ids are
/// kept, so pieces stay comparable with the mesh they came from.
LocalPiece migrate(const Communicator& comm, const LocalPiece& piece, const Partition& partition);

/// The local cells `cells` (ascending local indices) of a piece as a piece of their own:
/// the points they use, their fields and global ids (interfaces left empty).
LocalPiece subset_piece(const LocalPiece& piece, std::span<const std::int64_t> cells);

/// Pieces joined into one: cells ordered by global id, points with the same global id
/// merged (the first piece that has one gives its values). Fields must agree in name, type
/// and components. Interfaces left empty.
LocalPiece join_pieces(const std::vector<LocalPiece>& pieces);

}  // namespace strata::parallel
