// Parallel skeletons over oneTBB (the seeds' functors over elements).
//
// for_each(range, functor) applies a functor to every index of a range in parallel. A
// functor that declares a nested `Scratch` type gets one Scratch per worker thread, created
// lazily and reused across the chunks that thread runs, so kernels can keep per-thread
// buffers without locks: `void operator()(std::size_t index, Scratch& scratch) const`.
// A functor without one is called as `operator()(std::size_t index) const`.
// Exceptions thrown by a functor stop the loop and reach the caller (TBB rethrows them).
#pragma once

#include <cstddef>
#include <numeric>
#include <type_traits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_scan.h>

namespace strata {

/// A half-open range of indices [begin, end).
struct IndexRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
};

inline constexpr std::size_t kDefaultGrain = 4096;

namespace detail {
template <class F>
concept HasScratch = requires { typename F::Scratch; };
}  // namespace detail

/// Calls f(begin, end) on disjoint chunks covering the range, in parallel.
template <class F>
void for_each_chunk(IndexRange range, F&& f, std::size_t grain = kDefaultGrain) {
  if (range.size() <= grain) {
    if (range.size() > 0) f(range.begin, range.end);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(range.begin, range.end, grain),
                    [&](const tbb::blocked_range<std::size_t>& chunk) { f(chunk.begin(), chunk.end()); });
}

/// Applies `functor` to every index in `range`, with per-thread scratch when it asks for it.
template <class F>
void for_each(IndexRange range, const F& functor, std::size_t grain = kDefaultGrain) {
  if constexpr (detail::HasScratch<F>) {
    tbb::enumerable_thread_specific<typename F::Scratch> scratch;
    for_each_chunk(
        range,
        [&](std::size_t begin, std::size_t end) {
          auto& local = scratch.local();
          for (std::size_t i = begin; i < end; ++i) functor(i, local);
        },
        grain);
  } else {
    for_each_chunk(
        range,
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i) functor(i);
        },
        grain);
  }
}

/// Reduces f(begin, end) -> T over chunks with `combine`, starting from `identity`.
template <class T, class F, class Combine>
T reduce(IndexRange range, T identity, F&& f, Combine&& combine, std::size_t grain = kDefaultGrain) {
  if (range.size() <= grain) return range.size() ? combine(identity, f(range.begin, range.end)) : identity;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(range.begin, range.end, grain), identity,
      [&](const tbb::blocked_range<std::size_t>& chunk, T acc) { return combine(acc, f(chunk.begin(), chunk.end())); },
      combine);
}

/// In-place exclusive prefix sum; returns the total. values[i] becomes sum(values[0..i)).
template <class T>
T exclusive_scan(std::vector<T>& values) {
  if (values.size() < 1u << 16) {
    T total{};
    for (auto& v : values) {
      T next = total + v;
      v = total;
      total = next;
    }
    return total;
  }
  return tbb::parallel_scan(
      tbb::blocked_range<std::size_t>(0, values.size(), 1u << 14), T{},
      [&](const tbb::blocked_range<std::size_t>& chunk, T sum, bool is_final) {
        for (std::size_t i = chunk.begin(); i < chunk.end(); ++i) {
          T next = sum + values[i];
          if (is_final) values[i] = sum;
          sum = next;
        }
        return sum;
      },
      std::plus<T>());
}

/// Limits strata's worker threads for the lifetime of the returned object (0 = all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  void* control_ = nullptr;
};

/// Number of worker threads strata will use now.
int thread_count();

}  // namespace strata
