// Timing helpers shared by the benchmarks: medians of repeated runs after a warm-up.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "core/timer.hpp"

namespace strata::bench {

struct Timing {
  double median = 0, min = 0, max = 0;
};

/// Runs `f` once to warm up, then `runs` times, and returns the median, min and max seconds.
inline Timing time_runs(int runs, const std::function<void()>& f) {
  f();
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    Stopwatch clock;
    f();
    t.push_back(clock.seconds());
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.front(), t.back()};
}

}  // namespace strata::bench
