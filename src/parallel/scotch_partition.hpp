// PT-Scotch: partitioning a mesh that is already distributed, for graphs too big for one
// rank. Every rank builds its rows of the dual graph (its cells' face neighbours, those on
// other ranks found through the interface faces) and SCOTCH_dgraphPart partitions the whole
// graph in parallel. A job of one rank uses serial Scotch on the same graph (no MPI).
#pragma once

#include "parallel/distribute.hpp"
#include "parallel/partition.hpp"

namespace strata::parallel {

/// The new part of every local cell of `piece`, for options.parts parts (method ignored;
/// the weight field, if named, is read from the piece's cell fields). edge_cut and imbalance
/// are global, and the same on every rank. Collective.
Partition partition_distributed(const Communicator& comm, const LocalPiece& piece, const PartitionOptions& options);

}  // namespace strata::parallel
