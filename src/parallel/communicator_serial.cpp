// The Communicator without MPI (STRATA_MPI=OFF): every job is one rank, on the one-rank
// paths of communicator.cpp. A process that mpiexec started as one of several ranks stops
// at once, saying so, rather than each rank rendering the whole job alone.
#include "parallel/communicator.hpp"

namespace strata::parallel {

MpiSession::MpiSession(int*, char***) {
  if (const int ranks = launched_ranks(); launched_by_mpiexec() && ranks != 1)
    fail("strata was built without MPI (STRATA_MPI=OFF): it cannot run on {} ranks; run it without mpiexec, "
         "or build it with MPI",
         ranks > 1 ? fmt::format("{}", ranks) : std::string("several"));
}

MpiSession::~MpiSession() = default;

bool MpiSession::active() { return false; }

Communicator Communicator::single() { return Communicator(NativeComm{}, 0, 1); }

Communicator Communicator::world() { return single(); }

Communicator Communicator::self() { return single(); }

Communicator Communicator::duplicate(NativeComm) {
  fail("a communicator was given, but strata was built without MPI (STRATA_MPI=OFF)");
}

void Communicator::release() {}

}  // namespace strata::parallel
