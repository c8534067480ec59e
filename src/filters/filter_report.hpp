// What a filter tells its caller besides its output: its own time, the work it did and any
// warnings (an isovalue outside the field's range, say).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <optional>
#include <vector>

#include "filters/point_blend.hpp"

namespace strata::filters {

struct FilterReport {
  double seconds = 0;             ///< the filter's own time, without I/O
  std::size_t cells_visited = 0;  ///< cells examined (all of them without an index)
  std::size_t cells_tested = 0;   ///< cells whose range a span index tested (0 without one)
  std::vector<std::string> warnings;
  /// Asked for (ContourOptions / SliceOptions::report_cut_cells): per surface — one for a
  /// contour, one per plane for a slice — the ids of the cells it crossed, ascending. Given
  /// back as the options' `cells` while the field (or the points) keep their values, the
  /// filter visits only those and makes the same surface.
  std::vector<std::vector<std::uint32_t>> cut_cells;
  /// Asked for (the options' report_blend), and where the filter can tell: how each output
  /// point's fields were made from the input's (point_blend.hpp).
  std::optional<PointBlend> blend;
};

}  // namespace strata::filters
