// What a filter tells its caller besides its output: its own time, the work it did and any
// warnings (an isovalue outside the field's range, say).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace strata::filters {

struct FilterReport {
  double seconds = 0;             ///< the filter's own time, without I/O
  std::size_t cells_visited = 0;  ///< cells examined (all of them without an index)
  std::size_t cells_tested = 0;   ///< cells whose range a span index tested (0 without one)
  std::vector<std::string> warnings;
};

}  // namespace strata::filters
