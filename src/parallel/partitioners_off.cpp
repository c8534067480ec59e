// A build without METIS (STRATA_PARTITIONERS=OFF): the metis method refuses (partitioners.hpp).
#include "core/error.hpp"
#include "parallel/partitioners.hpp"

namespace strata::parallel {

bool metis_available() { return false; }

namespace detail {

Partition metis_partition(const mesh::Mesh&, int, std::span<const double>, int) {
  fail("partition: method 'metis' needs METIS, and strata was built without the partitioners "
       "(STRATA_PARTITIONERS=OFF); the methods shell and blocks work without them");
}

}  // namespace detail
}  // namespace strata::parallel
