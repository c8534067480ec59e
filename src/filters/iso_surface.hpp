// The engine behind contour and slice: marching tetrahedra over any cells, for several
// values in one pass, producing an indexed triangle mesh with shared (merged) vertices.
//
// The surface is described by the scalar at every point — a field for contours, a signed
// distance for slices. Cells that are not tetrahedra are split consistently (see
// tetrahedralize.hpp), so the surface is watertight wherever it is closed in the data.
// Work runs in two passes: triangles are generated per fixed chunk of cells in parallel
// (deterministic order whatever the thread count), then vertices on the same mesh edge are
// merged and their positions, fields and normals interpolated once, each in parallel.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/data_array.hpp"
#include "filters/plane.hpp"
#include "filters/point_blend.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

/// The scalar whose level sets are extracted: a point field, the signed distance to a
/// plane, or a function of position (evaluated once per point).
struct IsoScalars {
  const DataArray* field = nullptr;  ///< a point field, or null to use `plane` or `function`
  int component = 0;
  /// The plane's signed distance (unit normal): evaluated in a tight loop over the points,
  /// which a slice spends a fifth of its time on through `function`.
  std::optional<Plane> plane;
  std::function<double(const Vec3d&)> function;
};

struct IsoOptions {
  std::vector<double> values;
  /// Point fields to interpolate onto the surface (copied to Float32, same components).
  std::vector<const mesh::Field*> carry;
  /// Cell fields each triangle takes from the cell it was cut from (same type).
  std::vector<const mesh::Field*> carry_cells;
  bool normals = true;                  ///< per-vertex normals, pointing to increasing scalar
  /// Also "EdgeEnds" (Int64 x 3: the edge's two input point ids, the value's index) and
  /// "NormalSums" (Float64 x 3: the normals before normalising), so that a distributed run
  /// can finish the normals of vertices on partition seams exactly (parallel/seam_normals).
  bool seam_keys = false;
  /// With use_cell_list, only these cells, ascending: an index's answer, or the cut cells an
  /// earlier extraction of the same scalars reported (any superset of the crossed cells
  /// gives the same triangles in the same order as a full scan).
  std::span<const std::uint32_t> cells;
  bool use_cell_list = false;
  bool report_cut_cells = false;  ///< fill IsoStats::cut_cells
  bool report_blend = false;      ///< fill IsoStats::blend
};

struct IsoStats {
  std::size_t cells_visited = 0;
  std::size_t triangles = 0;
  std::vector<std::uint32_t> cut_cells;  ///< with report_cut_cells: the cells that gave triangles, ascending
  PointBlend blend;                      ///< with report_blend: how the carried fields were made
};

/// Extracts the level sets. The output is an UnstructuredMesh of triangles (Float32
/// points, Int32 ids) with the carried point and cell fields and, if asked, "Normals".
mesh::Mesh extract_iso_surface(const mesh::Mesh& input, const IsoScalars& scalars, const IsoOptions& options,
                               IsoStats* stats = nullptr);

}  // namespace strata::filters
