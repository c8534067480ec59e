// Threshold: the cells whose field lies in a range [lo, hi].
//
// A cell field is tested by its value. A point field is tested, as VTK's vtkThreshold does
// by default, at all of the cell's points (AllPoints), or at any of them (AnyPoint), or by
// the average over the cell's points (CellAverage: the value at the centre of a simplex).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct ThresholdOptions {
  std::string field;
  int component = 0;  ///< which component of a vector field; -1 for its magnitude
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  enum Criterion { AllPoints, AnyPoint, CellAverage } criterion = AllPoints;  ///< for point fields
  bool normals = true;  ///< per-vertex "Normals" on threshold()'s surface
};

/// keep[c] = 1 for the selected cells. NaN values are never in range.
std::vector<std::uint8_t> threshold_mask(const mesh::Mesh& input, const ThresholdOptions& options);

/// The boundary surface of the selected cells (boundary.hpp, with their point and cell
/// fields); for a mesh of at most 2D cells, the selected cells themselves.
mesh::Mesh threshold(const mesh::Mesh& input, const ThresholdOptions& options, FilterReport* report = nullptr);

/// The selected cells as an UnstructuredMesh with their point and cell fields.
mesh::Mesh threshold_cells(const mesh::Mesh& input, const ThresholdOptions& options, FilterReport* report = nullptr);

}  // namespace strata::filters
