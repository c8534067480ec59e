// CellArrays: cells as a reader gathers them (a shape code, an offset and 64-bit point ids
// per cell), packed into an UnstructuredMesh once the whole file has been read.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/unstructured_mesh.hpp"

namespace strata::io {

struct CellArrays {
  std::vector<std::uint8_t> shapes;        ///< CellShape codes (VTK's type ids)
  std::vector<std::int64_t> offsets{0};    ///< size() + 1 entries, from 0
  std::vector<std::int64_t> connectivity;  ///< point ids, 0-based

  std::size_t size() const { return shapes.size(); }
  void add(mesh::CellShape shape, std::span<const std::int64_t> ids) { add_vtk(static_cast<std::uint8_t>(shape), ids); }
  /// A cell of any VTK type, for a reader that tessellates (io/cell_tessellation.hpp).
  void add_vtk(std::uint8_t vtk_type, std::span<const std::int64_t> ids) {
    shapes.push_back(vtk_type);
    connectivity.insert(connectivity.end(), ids.begin(), ids.end());
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
};

/// The mesh of `points` (Float32 or Float64 triples) and `cells`: ids are Int32 when every
/// id and offset fits, Int64 otherwise; a mesh whose cells share one shape uses the
/// single-shape layout (no shapes, no offsets). Consumes `cells` to bound peak memory.
mesh::UnstructuredMesh make_unstructured(DataArray points, CellArrays&& cells);

/// The four cell sections of VTK PolyData, in VTK's order (which is also the order of its
/// cell data): vertices, lines, polygons and triangle strips.
enum class PolySection { Verts, Lines, Polys, Strips };

/// Adds the strata cells of one PolyData cell of `section` with point ids `v`: a poly-vertex
/// becomes vertices, a polyline segments, a polygon of more than four points a triangle fan
/// and a strip its triangles (every other one flipped, so all keep the strip's orientation).
/// `origin` records the PolyData cell (`cell`) of each strata cell, for its cell data.
/// False when there are too few ids for the section.
bool add_poly_cell(PolySection section, std::span<const std::int64_t> v, std::size_t cell, CellArrays& out,
                   std::vector<std::size_t>& origin);

}  // namespace strata::io
