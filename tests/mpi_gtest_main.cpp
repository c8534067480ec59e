// GoogleTest main for the parallel layer: under mpiexec every rank runs every test (tests
// are collective), only rank 0 prints, and the exit status is the same on all ranks. Started
// on its own, it is a job of one rank and MPI is not touched.
#include <gtest/gtest.h>

#include "parallel/communicator.hpp"

int main(int argc, char** argv) {
  strata::parallel::MpiSession mpi(&argc, &argv);
  testing::InitGoogleTest(&argc, argv);
  const auto world = strata::parallel::Communicator::world();
  if (world.rank() != 0) {
    auto& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
  return world.max(static_cast<std::int64_t>(failed)) != 0 ? 1 : 0;
}
