// Glyphs: an arrow per chosen point along a vector field, as ParaView's Glyph filter draws
// velocities and displacements. Each arrow is a shaft (a prism of `sides` faces) and a
// cone tip, pointing along the vector, as long as scale * |v| (or scale, with
// scale_by_magnitude off), at up to `max_glyphs` points taken at an even stride through the
// point order (ParaView's "Every Nth Point"). Points whose vector is zero get no arrow.
#pragma once

#include <string>

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct GlyphOptions {
  std::string vector;              ///< a point field of 2 or 3 components
  double scale = 1.0;              ///< length per unit of the vector (or the length)
  bool scale_by_magnitude = true;  ///< off: every arrow `scale` long
  std::size_t max_glyphs = 5000;   ///< ParaView's default for its glyph count
  int sides = 8;                   ///< faces around the shaft and the cone (3 to 32)
};

/// Triangles (Float32 points, Int32 ids) with "Normals" and, at every vertex of an arrow,
/// the values of the input's point fields at its point (so arrows colour by any of them).
mesh::Mesh glyphs(const mesh::Mesh& input, const GlyphOptions& options, FilterReport* report = nullptr);

}  // namespace strata::filters
