#include "io/read_options.hpp"

#include <cmath>

#include "core/error.hpp"

namespace strata::io {

std::size_t select_time_step(const std::string& path, const std::vector<double>& times, const ReadOptions& options) {
  if (options.step && options.time) fail("{}: give a time step or a time, not both", path);
  if (times.empty()) {
    if ((options.step && *options.step != 0) || options.time)
      fail("{}: the file has no time steps (only step 0 can be read)", path);
    return 0;
  }
  if (options.step) {
    if (*options.step >= times.size())
      fail("{}: time step {} is out of range: the file has {} (0..{})", path, *options.step, times.size(),
           times.size() - 1);
    return *options.step;
  }
  std::size_t best = 0;
  if (options.time)
    for (std::size_t i = 1; i < times.size(); ++i)
      if (std::abs(times[i] - *options.time) < std::abs(times[best] - *options.time)) best = i;
  return best;
}

}  // namespace strata::io
