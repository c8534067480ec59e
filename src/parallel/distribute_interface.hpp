// Matching what pieces share across ranks, by global ids: which local points other ranks
// also use, and which locally exposed faces another rank's cell has too.
//
// Every id or face key is sent to a "home" rank chosen by hashing it; the home sees all the
// ranks that hold it and answers each of them. Two alltoall rounds per question, and a job
// of one rank sends nothing (nothing is shared).
#pragma once

#include <cstdint>
#include <vector>

#include "parallel/distribute.hpp"

namespace strata::parallel {

/// A local face (cell, face index in its shape) that a cell on another rank also has.
struct SharedFace {
  std::uint32_t cell;
  std::uint8_t local;
  std::int32_t partner_rank;
  std::int64_t partner_cell;  ///< the other cell's local index on partner_rank
};

/// The piece's exposed faces (those no other local cell has) that another rank's cell also
/// has, matched by their sorted global point ids. Only faces whose points are all interface
/// points can match, so interface_points must be set. Collective.
std::vector<SharedFace> match_shared_faces(const Communicator& comm, const LocalPiece& piece);

/// For each local point, 1 if another rank's piece also has its global id. Collective.
std::vector<std::uint8_t> match_shared_points(const Communicator& comm, const std::vector<std::int64_t>& global_points);

/// Home rank of a key (a splitmix hash, so consecutive ids spread over the ranks).
int home_rank(std::uint64_t key, int ranks);

}  // namespace strata::parallel
