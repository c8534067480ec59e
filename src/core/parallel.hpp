// Parallel skeletons over oneTBB (the seeds' functors over elements).
//
// for_each(range, functor) applies a functor to every index of a range in parallel. A
// functor that declares a nested `Scratch` type gets one Scratch per worker thread, created
// lazily and reused across the chunks that thread runs, so kernels can keep per-thread
// buffers without locks: `void operator()(std::size_t index, Scratch& scratch) const`.
// A functor without one is called as `operator()(std::size_t index) const`.
// Exceptions thrown by a functor stop the loop and reach the caller (TBB rethrows them).
//
// Only core/parallel.cpp includes TBB. The templates here compile just the loop body and
// hand it to the scheduler as a FunctionRef (one indirect call per chunk of `grain`
// indices), so a kernel instantiated for ten element types costs ten loop bodies, not ten
// copies of TBB's task machinery: that machinery was most of the library's compile time.
#pragma once

#include <cstddef>
#include <optional>
#include <type_traits>
#include <vector>

#include "core/function_ref.hpp"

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

/// Runs body(begin, end) on disjoint chunks of at most about `grain` indices covering the
/// range, in parallel (TBB's auto partitioner).
void parallel_chunks(IndexRange range, FunctionRef<void(std::size_t, std::size_t)> body, std::size_t grain);
/// This thread's slot in the current task arena, in [0, worker_slots()).
std::size_t worker_slot();
/// The number of slots of the current task arena (its maximum concurrency).
std::size_t worker_slots();
}  // namespace detail

/// Runs body(k) for every k in [0, count), in parallel, one index a task (for loops over
/// chunks that a caller has already cut to size).
void for_each_task(std::size_t count, FunctionRef<void(std::size_t)> body);

/// One T per worker thread, built on first use by that thread and kept for the object's
/// lifetime (TBB's enumerable_thread_specific, without its per-type task code).
template <class T>
class PerThread {
 public:
  PerThread() : slots_(detail::worker_slots()) {}

  /// The calling thread's T, default-constructed on its first call.
  T& local() {
    Slot& slot = slots_[detail::worker_slot()];
    if (!slot.value) slot.value.emplace();
    return *slot.value;
  }

 private:
  struct alignas(64) Slot {  // a cache line each: threads write their own slot
    std::optional<T> value;
  };
  std::vector<Slot> slots_;
};

/// Calls f(begin, end) on disjoint chunks covering the range, in parallel.
template <class F>
void for_each_chunk(IndexRange range, F&& f, std::size_t grain = kDefaultGrain) {
  if (range.size() <= grain) {
    if (range.size() > 0) f(range.begin, range.end);
    return;
  }
  detail::parallel_chunks(range, f, grain);
}

/// Applies `functor` to every index in `range`, with per-thread scratch when it asks for it.
template <class F>
void for_each(IndexRange range, const F& functor, std::size_t grain = kDefaultGrain) {
  if constexpr (detail::HasScratch<F>) {
    PerThread<typename F::Scratch> scratch;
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
/// The chunks are fixed by `grain` and combined in order, so the result does not depend on
/// how the threads were scheduled (floating-point sums come out the same every run).
template <class T, class F, class Combine>
T reduce(IndexRange range, T identity, F&& f, Combine&& combine, std::size_t grain = kDefaultGrain) {
  if (range.size() <= grain) return range.size() ? combine(identity, f(range.begin, range.end)) : identity;
  struct Part {  // not vector<bool>'s shared bits: each chunk writes its own part
    T value;
  };
  const std::size_t chunks = (range.size() + grain - 1) / grain;
  std::vector<Part> parts(chunks, Part{identity});
  for_each_task(chunks, [&](std::size_t k) {
    const std::size_t begin = range.begin + k * grain;
    const std::size_t end = begin + grain < range.end ? begin + grain : range.end;
    parts[k].value = f(begin, end);
  });
  T total = identity;
  for (Part& part : parts) total = combine(total, part.value);
  return total;
}

/// In-place exclusive prefix sum; returns the total. values[i] becomes sum(values[0..i)).
template <class T>
T exclusive_scan(std::vector<T>& values) {
  const auto serial = [&](std::size_t begin, std::size_t end, T sum) {
    for (std::size_t i = begin; i < end; ++i) {
      T next = sum + values[i];
      values[i] = sum;
      sum = next;
    }
    return sum;
  };
  constexpr std::size_t kChunk = 1u << 14;
  if (values.size() < 4 * kChunk) return serial(0, values.size(), T{});
  // Chunk totals in parallel, their running sum, then each chunk scanned from its start.
  const std::size_t chunks = (values.size() + kChunk - 1) / kChunk;
  const auto end_of = [&](std::size_t k) { return k + 1 == chunks ? values.size() : (k + 1) * kChunk; };
  std::vector<T> start(chunks);
  for_each_task(chunks, [&](std::size_t k) {
    T sum{};
    for (std::size_t i = k * kChunk; i < end_of(k); ++i) sum = sum + values[i];
    start[k] = sum;
  });
  T total{};
  for (T& s : start) {
    const T next = total + s;
    s = total;
    total = next;
  }
  for_each_task(chunks, [&](std::size_t k) { serial(k * kChunk, end_of(k), start[k]); });
  return total;
}

/// Runs a and b, possibly at the same time.
void parallel_invoke(FunctionRef<void()> a, FunctionRef<void()> b);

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

/// The cores this process may run on: its CPU affinity (under mpiexec, the cores the rank is
/// bound to), at least 1.
int cores_available();

}  // namespace strata
