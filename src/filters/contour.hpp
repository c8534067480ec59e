// Contour: isosurfaces of a point field for one or many values, in one pass.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

class SpanIndex;

struct ContourOptions {
  std::string field;                 ///< a point field, or a cell field (averaged to the points first)
  int component = 0;                 ///< which component of a vector field
  std::vector<double> values;        ///< isovalues
  /// Fields to carry onto the surface besides the contoured one: point fields are
  /// interpolated, cell fields taken from the cell each triangle was cut from. {"*"}, the
  /// default as in ParaView, carries all of them; {} only the contoured field.
  std::vector<std::string> carry = {"*"};
  bool normals = true;               ///< "Normals" from the field gradient (towards increasing value)
  bool seam_keys = false;            ///< see IsoOptions::seam_keys (distributed runs)
  /// Only these cells, ascending: a superset of those the surfaces cross, such as the
  /// FilterReport::cut_cells of an earlier contour of the same values on the same field
  /// contents. The surface is then the same as a full scan's, in the same order.
  std::optional<std::span<const std::uint32_t>> cells;
  bool report_cut_cells = false;     ///< fill FilterReport::cut_cells (one list)
  bool report_blend = false;         ///< fill FilterReport::blend
};

/// Triangles (Float32 points, Int32 ids, shared vertices) carrying the contoured field, the
/// carried fields and the normals. Values outside the field's range contribute nothing and
/// add a warning; a missing field is an error listing the fields present. With `index`
/// (built for the same field), only the cells it reports as active are visited.
mesh::Mesh contour(const mesh::Mesh& input, const ContourOptions& options, FilterReport* report = nullptr,
                   const SpanIndex* index = nullptr);

/// Fields a surface filter carries: point fields to interpolate, cell fields to copy.
struct CarriedFields {
  std::vector<const mesh::Field*> points, cells;
};

/// The point and cell fields named in `names` ({"*"}: all of them), each once, in mesh
/// order. A name that is neither is an error listing the fields present.
CarriedFields select_carried_fields(const mesh::Mesh& input, const std::vector<std::string>& names);

}  // namespace strata::filters
