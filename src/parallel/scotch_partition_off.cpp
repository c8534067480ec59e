// A build without PT-Scotch (STRATA_PARTITIONERS=OFF, or STRATA_MPI=OFF: PT-Scotch is an MPI
// library): the scotch repartition refuses (partitioners.hpp).
#include "core/error.hpp"
#include "parallel/partitioners.hpp"
#include "parallel/scotch_partition.hpp"

namespace strata::parallel {

bool scotch_available() { return false; }

Partition partition_distributed(const Communicator&, const LocalPiece&, const PartitionOptions&) {
  fail("partition: method 'scotch' needs PT-Scotch, and strata was built without it (it needs "
       "STRATA_PARTITIONERS=ON and STRATA_MPI=ON); the methods shell and blocks work without it");
}

}  // namespace strata::parallel
