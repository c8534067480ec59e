#include "parallel/communicator.hpp"

#include <gtest/gtest.h>

namespace strata::parallel {
namespace communicator_test {

TEST(Communicator, ReductionsSeeEveryRank) {
  const auto comm = Communicator::world();
  const int p = comm.size();
  EXPECT_EQ(comm.sum(std::int64_t{comm.rank()}), std::int64_t{p} * (p - 1) / 2);
  EXPECT_EQ(comm.max(static_cast<double>(comm.rank())), p - 1);
  EXPECT_EQ(comm.min(static_cast<double>(comm.rank())), 0);
}

TEST(Communicator, GatherAndAlltoallKeepRankOrder) {
  const auto comm = Communicator::world();
  const std::vector<int> mine(static_cast<std::size_t>(comm.rank()), comm.rank());  // rank 0 sends nothing
  const auto gathered = comm.gather(as_bytes_of(mine));
  if (comm.is_root()) {
    ASSERT_EQ(static_cast<int>(gathered.size()), comm.size());
    for (int r = 0; r < comm.size(); ++r) EXPECT_EQ(from_bytes<int>(gathered[r]), std::vector<int>(r, r));
  }
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(comm.size()));
  for (int r = 0; r < comm.size(); ++r) out[r] = std::vector<std::byte>(static_cast<std::size_t>(r + 1), std::byte(comm.rank()));
  const auto in = comm.alltoall(out);
  for (int r = 0; r < comm.size(); ++r) {
    ASSERT_EQ(in[r].size(), static_cast<std::size_t>(comm.rank() + 1));
    for (std::byte b : in[r]) EXPECT_EQ(b, std::byte(r));
  }
}

TEST(Communicator, AnErrorOnOneRankReachesAll) {
  const auto comm = Communicator::world();
  const int faulty = comm.size() - 1;  // a non-root rank whenever there are two or more
  try {
    collectively(comm, [&] {
      if (comm.rank() == faulty) fail("piece {} is unreadable", faulty);
    });
    FAIL() << "no error";
  } catch (const RemoteError& e) {
    EXPECT_EQ(e.origin(), faulty);
    EXPECT_NE(std::string(e.what()).find(fmt::format("piece {} is unreadable", faulty)), std::string::npos) << e.what();
  }
  // Afterwards the ranks still talk.
  EXPECT_EQ(comm.sum(std::int64_t{1}), comm.size());
}

TEST(Communicator, ResultsPassThroughWhenAllSucceed) {
  const auto comm = Communicator::world();
  EXPECT_EQ(collectively(comm, [&] { return comm.rank() * 2; }), comm.rank() * 2);
}

}  // namespace communicator_test
}  // namespace strata::parallel
