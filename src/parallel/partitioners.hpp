// The graph partitioners strata links when it is built with them (STRATA_PARTITIONERS=ON):
// METIS (metis_partition.cpp) and PT-Scotch (scotch_partition.cpp, which also needs
// STRATA_MPI=ON: PT-Scotch is an MPI library). Without them, partitioners_off.cpp and
// scotch_partition_off.cpp stand in: the methods that need them refuse, saying which option
// the build lacked, and the others (shell, blocks) work as ever.
#pragma once

#include <cstdint>
#include <span>

#include "mesh/mesh.hpp"
#include "mesh/topology.hpp"
#include "parallel/partition.hpp"

namespace strata::parallel {

/// Whether this build partitions with METIS (PartitionMethod::Metis; Auto picks Blocks for
/// an unstructured mesh without it).
bool metis_available();
/// Whether this build repartitions distributed meshes with PT-Scotch (partition_distributed).
bool scotch_available();

namespace detail {

/// Faces between cells of different parts, over the dual graph's rows (each face is seen
/// from both of its cells).
std::int64_t graph_edge_cut(const mesh::DualGraph& graph, std::span<const std::int32_t> part);

/// METIS k-way into `parts` parts (partition.hpp); throws strata::Error where the build has
/// no METIS.
Partition metis_partition(const mesh::Mesh& mesh, int parts, std::span<const double> weights, int seed);

}  // namespace detail
}  // namespace strata::parallel
