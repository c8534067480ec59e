// Building pieces: the cells of a source mesh, renumbered onto a subset of its points, with
// their fields. Shared by extraction, adoption and migration.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "filters/surface_output.hpp"
#include "mesh/mesh.hpp"

namespace strata::parallel::detail {

// Coordinates of points `ids`, in the source's own element type for an unstructured mesh
// and of a curvilinear grid (so that pieces compute bit for bit what the whole mesh does),
// Float64 for the implicit grids (whose coordinates are computed in double).
inline DataArray select_points(const mesh::Mesh& source, std::span<const std::int64_t> ids) {
  if (const auto* u = std::get_if<mesh::UnstructuredMesh>(&source.geometry()))
    return filters::gather_tuples(u->points(), ids);
  if (const auto* g = std::get_if<mesh::StructuredGrid>(&source.geometry()))
    return filters::gather_tuples(g->points(), ids);
  std::vector<double> xyz(ids.size() * 3);
  mesh::visit_cells(source, [&](const auto& s) {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const Vec3d p = s.point(ids[i]);
      xyz[3 * i] = p.x, xyz[3 * i + 1] = p.y, xyz[3 * i + 2] = p.z;
    }
  });
  return DataArray::owned(std::move(xyz), 3);
}

// The cells `cells` of `source` as an unstructured mesh over `points`, with source point id
// q renamed local(q); one shape for all when they share it (the single-shape fast path).
template <class Local>
mesh::Mesh assemble_cells(const mesh::Mesh& source, std::span<const std::int64_t> cells, const Local& local,
                          DataArray points) {
  std::vector<std::uint8_t> shapes(cells.size());
  std::vector<std::int32_t> offsets(cells.size() + 1, 0), connectivity;
  mesh::visit_cells(source, [&](const auto& s) {
    mesh::CellIds ids;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      s.get(static_cast<std::size_t>(cells[i]), ids);
      shapes[i] = static_cast<std::uint8_t>(ids.shape);
      for (int k = 0; k < ids.count; ++k) connectivity.push_back(local(ids.ids[k]));
      offsets[i + 1] = static_cast<std::int32_t>(connectivity.size());
    }
  });
  const bool one_shape = std::adjacent_find(shapes.begin(), shapes.end(), std::not_equal_to<>()) == shapes.end();
  if (one_shape) {
    // A piece with no cells keeps the source's shape so that it is a valid mesh of its kind.
    mesh::CellShape shape = mesh::CellShape::Tetra;
    if (!shapes.empty()) {
      shape = static_cast<mesh::CellShape>(shapes[0]);
    } else if (source.cell_count() > 0) {
      mesh::visit_cells(source, [&](const auto& s) { shape = s.shape(0); });
    }
    return mesh::Mesh(mesh::UnstructuredMesh(std::move(points), shape, DataArray::owned(std::move(connectivity))));
  }
  return mesh::Mesh(mesh::UnstructuredMesh(std::move(points), DataArray::owned(std::move(shapes)),
                                           DataArray::owned(std::move(offsets)),
                                           DataArray::owned(std::move(connectivity))));
}

// Point fields at `points`, cell fields at `cells`, global fields as they are.
inline void copy_fields(const mesh::Mesh& source, std::span<const std::int64_t> points,
                        std::span<const std::int64_t> cells, mesh::Mesh& out) {
  for (const mesh::Field& f : source.fields().all()) {
    mesh::Field copy{f.name, f.association, f.data};
    if (f.association == mesh::Association::Point) copy.data = filters::gather_tuples(f.data, points);
    if (f.association == mesh::Association::Cell) copy.data = filters::gather_tuples(f.data, cells);
    out.add_field(std::move(copy));
  }
}

}  // namespace strata::parallel::detail
