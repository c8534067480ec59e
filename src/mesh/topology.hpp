// Derived topology: unique edges, unique faces with their one or two cells (the dual graph
// used for partitioning) and the boundary.
//
// All of it runs in expected O(N) and in parallel: every edge or face is filed under its
// smallest point id (a counting sort), and each point's short list is then sorted and
// matched on its own. Results are deterministic, whatever the thread count. Ids are 32-bit
// (half the memory traffic of VTK's 64-bit ids); a mesh with 2^32 - 1 or more points or
// cells is rejected with an error.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.hpp"

namespace strata::mesh {

inline constexpr std::uint32_t kNoCell = 0xffffffffu;

/// Unique edges of all cells, each as (smaller id, larger id), sorted.
std::vector<std::array<std::uint32_t, 2>> unique_edges(const Mesh& mesh);

/// Unique faces of the mesh's highest-dimensional cells: 2D faces of 3D cells, or the edges
/// of 2D cells in a surface mesh. Lower-dimensional cells are not faces of anything here.
struct FaceTopology {
  std::vector<std::uint8_t> sizes;                      ///< vertices per face: 2, 3 or 4
  std::vector<std::array<std::uint32_t, 4>> vertices;   ///< ordered outward from cells[f][0]
  std::vector<std::array<std::uint32_t, 2>> cells;      ///< adjacent cells; [1] is kNoCell on the boundary
  std::vector<std::array<std::uint8_t, 2>> local_faces; ///< index of the face within each cell

  std::size_t size() const { return sizes.size(); }
  bool is_boundary(std::size_t face) const { return cells[face][1] == kNoCell; }
};

/// Throws strata::Error if a face is shared by more than two cells (a non-manifold mesh).
FaceTopology unique_faces(const Mesh& mesh);

/// A face of a cell: the cell and the face's index in the cell's shape table.
struct CellFace {
  std::uint32_t cell;
  std::uint8_t local;
};

/// Faces of the highest-dimensional cells that belong to exactly one kept cell, in a
/// deterministic order: the boundary of the whole mesh, or of the cells with keep[c] != 0
/// (the surface of a threshold or of an element clip). Cheaper than unique_faces when only
/// the boundary is wanted.
std::vector<CellFace> exposed_faces(const Mesh& mesh, std::span<const std::uint8_t> keep = {});

/// Indices of the faces that belong to exactly one cell.
std::vector<std::uint32_t> boundary_faces(const FaceTopology& faces);

/// Cells adjacent through faces, in compressed rows: the neighbours of cell c are
/// neighbors[offsets[c] .. offsets[c + 1]).
struct DualGraph {
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> neighbors;
};
DualGraph dual_graph(const FaceTopology& faces, std::size_t cell_count);

}  // namespace strata::mesh
