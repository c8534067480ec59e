// Mesh: one of the three mesh kinds plus its point and cell fields.
//
// Algorithms are written once against a "cell source" — any of UnstructuredCells<Id, Real>,
// UniformGrid, StructuredGrid or ShellGrid — which all offer
//   cell_count(), point_count(), shape(cell), get(cell, CellIds&), point(id) -> Vec3d.
// visit_cells(mesh, f) resolves the mesh kind and its element types once and calls f with
// the typed source, so the inner loops inline. for_each_cell(mesh, functor) runs a functor
// over every cell in parallel with the vertex coordinates loaded.
#pragma once

#include <optional>
#include <string_view>
#include <variant>

#include "core/math.hpp"
#include "core/parallel.hpp"
#include "mesh/field.hpp"
#include "mesh/shell_grid.hpp"
#include "mesh/structured_grid.hpp"
#include "mesh/uniform_grid.hpp"
#include "mesh/unstructured_mesh.hpp"

namespace strata::mesh {

/// New kinds go at the end: kind_name() and the in-situ topology keys use the index.
using Geometry = std::variant<UnstructuredMesh, UniformGrid, ShellGrid, StructuredGrid>;

class Mesh {
 public:
  Mesh() = default;
  Mesh(Geometry geometry) : geometry_(std::move(geometry)) {}

  const Geometry& geometry() const { return geometry_; }
  /// "unstructured", "uniform", "shell" or "structured".
  std::string_view kind_name() const;
  std::size_t cell_count() const;
  std::size_t point_count() const;

  FieldSet& fields() { return fields_; }
  const FieldSet& fields() const { return fields_; }
  /// Adds a field after checking it has one tuple per point or per cell.
  void add_field(Field field);

  /// Bounds of the points.
  Aabb bounds() const;
  /// Cells by shape, indexed by the shape's code (use all_shapes() to iterate).
  std::array<std::size_t, 256> shape_counts() const;
  /// Bytes of memory the mesh holds alive itself (owned arrays), and bytes it merely views.
  struct Memory {
    std::size_t owned = 0;
    std::size_t viewed = 0;
  };
  Memory memory() const;
  /// The one shape of every cell, when the mesh has only one (the implicit grids always do).
  std::optional<CellShape> single_shape() const;
  /// The highest cell dimension present (3 for volume meshes); -1 for no cells.
  int dimension() const;

 private:
  Geometry geometry_;
  FieldSet fields_;
};

/// Calls f(source) with the typed cell source of `mesh`'s geometry.
template <class F>
decltype(auto) visit_cells(const Mesh& mesh, F&& f) {
  return std::visit([&](const auto& geometry) -> decltype(auto) { return geometry.visit_cells(f); },
                    mesh.geometry());
}

/// Loads cell `index` with coordinates from a cell source.
template <class Source>
inline void load_cell(const Source& source, std::size_t index, Cell& cell) {
  source.get(index, cell);
  for (int k = 0; k < cell.count; ++k) cell.points[k] = source.point(cell.ids[k]);
}


/// Runs functor(cell_index, const Cell&) — or (cell_index, const Cell&, Scratch&) when the
/// functor declares a Scratch type — for every cell, in parallel.
template <class F>
void for_each_cell(const Mesh& mesh, const F& functor, std::size_t grain = 2048) {
  visit_cells(mesh, [&](const auto& source) {
    if constexpr (strata::detail::HasScratch<F>) {
      PerThread<typename F::Scratch> scratch;
      for_each_chunk(
          IndexRange{0, source.cell_count()},
          [&](std::size_t begin, std::size_t end) {
            auto& local = scratch.local();
            Cell cell;
            for (std::size_t i = begin; i < end; ++i) {
              load_cell(source, i, cell);
              functor(i, cell, local);
            }
          },
          grain);
    } else {
      for_each_chunk(
          IndexRange{0, source.cell_count()},
          [&](std::size_t begin, std::size_t end) {
            Cell cell;
            for (std::size_t i = begin; i < end; ++i) {
              load_cell(source, i, cell);
              functor(i, cell);
            }
          },
          grain);
    }
  });
}

}  // namespace strata::mesh
