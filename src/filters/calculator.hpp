// Calculator: a new field from an expression over the fields and coordinates of a mesh, as
// ParaView's Calculator makes one (expression.hpp has the syntax).
#pragma once

#include <string>
#include <vector>

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct CalculatorOptions {
  /// One expression per component: one for a scalar, three for a vector (up to 9).
  std::vector<std::string> expressions;
  std::string result = "Result";                          ///< the new field's name (ParaView's default)
  mesh::Association association = mesh::Association::Point;  ///< over point fields and coordinates, or cell fields
};

/// The input with the Float64 field `result` added (replacing one of that name), of as many
/// components as expressions. Over cells, the names are cell fields and coordsX/Y/Z the
/// cells' centres.
mesh::Mesh calculate(const mesh::Mesh& input, const CalculatorOptions& options, FilterReport* report = nullptr);

}  // namespace strata::filters
