// Extracts: Ascent's relay extract, written as VTK that ParaView opens — per cycle a .pvtu
// whose pieces are the ranks' cells (each rank writes its own piece, in parallel), and one
// .pvd series index listing every cycle written so far.
//
//   <dir>/<path>_000010.pvtu, <dir>/<path>_000010/<path>_000010_<rank>.vtu, <dir>/<path>.pvd
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "parallel/communicator.hpp"

namespace strata::insitu {

/// One extract's files across the cycles: remembers what the .pvd lists.
class ExtractSeries {
 public:
  /// `base`: the extract's path without extension ("out/run"), relative to the working dir.
  explicit ExtractSeries(std::string base) : base_(std::move(base)) {}

  /// Writes this rank's `piece` of the cycle (collective) and, on rank 0, the .pvtu and the
  /// .pvd; returns the .pvtu path. `fields`: the fields to keep (empty: all).
  std::string write(const parallel::Communicator& comm, mesh::Mesh piece, std::int64_t cycle, double time,
                    const std::vector<std::string>& fields);

  const std::string& base() const { return base_; }

 private:
  struct Entry {
    double time;
    std::string file;  ///< relative to the .pvd's folder
  };
  std::string base_;
  std::vector<Entry> entries_;
};

/// The XML of a .pvd collection listing `files` at `times` (ParaView's time series).
std::string pvd_text(const std::vector<std::pair<double, std::string>>& steps);

}  // namespace strata::insitu
