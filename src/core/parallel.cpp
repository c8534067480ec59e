// The one file that includes TBB's scheduler: every parallel skeleton in core/parallel.hpp
// reaches TBB through these few non-template functions.
#include "core/parallel.hpp"

#include <sched.h>

#include <algorithm>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include "core/error.hpp"

namespace strata {
namespace detail {

void parallel_chunks(IndexRange range, FunctionRef<void(std::size_t, std::size_t)> body, std::size_t grain) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(range.begin, range.end, grain),
                    [&](const tbb::blocked_range<std::size_t>& chunk) { body(chunk.begin(), chunk.end()); });
}

std::size_t worker_slot() {
  // Outside any parallel region a thread that never joined an arena reads "not
  // initialized" (negative); it runs alone then, and slot 0 is the one it would get.
  const int slot = tbb::this_task_arena::current_thread_index();
  if (slot < 0) return 0;
  if (static_cast<std::size_t>(slot) >= worker_slots())
    fail("internal error: worker slot {} outside the arena's {}", slot, worker_slots());
  return static_cast<std::size_t>(slot);
}

std::size_t worker_slots() { return static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()); }

}  // namespace detail

void for_each_task(std::size_t count, FunctionRef<void(std::size_t)> body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [&](const tbb::blocked_range<std::size_t>& chunk) {
    for (std::size_t k = chunk.begin(); k < chunk.end(); ++k) body(k);
  });
}

void parallel_invoke(FunctionRef<void()> a, FunctionRef<void()> b) { tbb::parallel_invoke(a, b); }

ThreadLimit::ThreadLimit(int threads) {
  if (threads > 0)
    control_ = new tbb::global_control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
}

ThreadLimit::~ThreadLimit() { delete static_cast<tbb::global_control*>(control_); }

int cores_available() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int thread_count() {
  return static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

}  // namespace strata
