// Slice: the geometric cut of a mesh by one or several planes — a contour of the signed
// distance, with the point fields interpolated onto it. (The texture-mapped slice, which
// builds no geometry, belongs to the renderer.)
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "filters/filter_report.hpp"
#include "filters/plane.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct SliceOptions {
  std::vector<Plane> planes;
  std::vector<std::string> carry = {"*"};  ///< fields to carry ({"*"}: all), as ContourOptions::carry
  bool normals = true;                     ///< "Normals": the plane's normal at each vertex
  /// Empty: every cell is tested. Otherwise one list per plane, ascending: a superset of the
  /// cells that plane crosses, such as the FilterReport::cut_cells of an earlier slice of
  /// the same points (the same surface results, in the same order).
  std::vector<std::span<const std::uint32_t>> cells;
  bool report_cut_cells = false;           ///< fill FilterReport::cut_cells (one list per plane)
  bool report_blend = false;               ///< fill FilterReport::blend (the planes' one after the other)
};

/// Triangles of every plane's cut, one after the other, with shared vertices within each.
mesh::Mesh slice(const mesh::Mesh& input, const SliceOptions& options, FilterReport* report = nullptr);

/// Concatenates triangle (or line) meshes that carry the same point and cell fields.
mesh::Mesh append_surfaces(const std::vector<mesh::Mesh>& parts);

}  // namespace strata::filters
