#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "core/error.hpp"

namespace strata {
namespace parallel_test {

struct CountWithScratch {
  struct Scratch {
    std::vector<int> buffer = std::vector<int>(4);
    long calls = 0;
  };
  std::atomic<long>* total;
  void operator()(std::size_t i, Scratch& scratch) const {
    scratch.buffer[i % 4] += 1;  // per-thread state needs no lock
    ++scratch.calls;
    total->fetch_add(static_cast<long>(i));
  }
};

TEST(Parallel, ForEachVisitsEveryIndexOnce) {
  std::vector<int> hits(100000, 0);
  for_each(IndexRange{0, hits.size()}, [&](std::size_t i) { hits[i] += 1; }, 100);
  for (int h : hits) ASSERT_EQ(h, 1);
}

TEST(Parallel, ForEachGivesEachThreadItsScratch) {
  std::atomic<long> total{0};
  for_each(IndexRange{10, 1010}, CountWithScratch{&total}, 16);
  long expected = 0;
  for (long i = 10; i < 1010; ++i) expected += i;
  EXPECT_EQ(total.load(), expected);
}

TEST(Parallel, ReduceAndScan) {
  const long sum = reduce(
      IndexRange{0, 1000000}, 0L,
      [](std::size_t b, std::size_t e) {
        long s = 0;
        for (std::size_t i = b; i < e; ++i) s += static_cast<long>(i % 7);
        return s;
      },
      std::plus<long>());
  long expected = 0;
  for (long i = 0; i < 1000000; ++i) expected += i % 7;
  EXPECT_EQ(sum, expected);

  std::vector<std::uint32_t> values(200000, 3);
  EXPECT_EQ(exclusive_scan(values), 600000u);
  EXPECT_EQ(values[0], 0u);
  EXPECT_EQ(values[199999], 599997u);
}

TEST(Parallel, ReduceGivesTheSameFloatingSumEveryRun) {
  // Fixed chunks combined in order: the sum does not depend on the threads' schedule.
  std::vector<double> values(300000);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 1.0 / static_cast<double>(i + 1);
  const auto sum = [&] {
    return reduce(
        IndexRange{0, values.size()}, 0.0,
        [&](std::size_t b, std::size_t e) {
          double s = 0;
          for (std::size_t i = b; i < e; ++i) s += values[i];
          return s;
        },
        std::plus<double>(), 1000);
  };
  double expected = 0;
  for (std::size_t b = 0; b < values.size(); b += 1000) {
    double s = 0;
    for (std::size_t i = b; i < b + 1000; ++i) s += values[i];
    expected += s;
  }
  for (int run = 0; run < 5; ++run) ASSERT_EQ(sum(), expected);
}

TEST(Parallel, ExceptionsReachTheCaller) {
  EXPECT_THROW(for_each(IndexRange{0, 100000}, [](std::size_t i) {
                 if (i == 5000) fail("bad element {}", i);
               }),
               Error);
}

TEST(Parallel, ThreadLimitApplies) {
  ThreadLimit limit(1);
  EXPECT_EQ(thread_count(), 1);
}

TEST(Error, CarriesLocation) {
  try {
    fail_at(SourceLocation{"grid.vtu", 1234, std::nullopt}, "truncated {}", "array");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "grid.vtu: byte 1234: truncated array");
    EXPECT_EQ(e.message(), "truncated array");
  }
  try {
    fail_at(SourceLocation{"mesh.msh", std::nullopt, 17}, "bad tag");
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "mesh.msh:17: bad tag");
  }
}

}  // namespace parallel_test
}  // namespace strata
