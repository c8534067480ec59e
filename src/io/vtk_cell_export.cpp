#include "io/vtk_cell_export.hpp"

#include <limits>

#include "core/parallel.hpp"
#include "io/array_ops.hpp"
#include "io/owned_array.hpp"

namespace strata::io {
namespace {

using mesh::CellShape;

constexpr std::size_t kOctahedron = static_cast<std::size_t>(CellShape::Octahedron);

// The offsets of a mixed mesh without their leading 0: a view of the same memory (valid
// while the mesh lives, which outlasts any VtkCells made from it).
DataArray drop_first(const DataArray& offsets) {
  RawLayout layout = offsets.layout();
  layout.base[0] += layout.stride;
  layout.count -= 1;
  return offsets.visit([&](auto view) {
    using T = typename decltype(view)::value_type;
    return DataArray(ArrayView<T>::from_layout(layout));
  });
}

template <class Id>
DataArray regular_offsets(std::size_t cells, int per_cell) {
  std::vector<Id> out(cells);
  for_each_chunk(IndexRange{0, cells}, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) out[i] = static_cast<Id>((i + 1) * static_cast<std::size_t>(per_cell));
  });
  return DataArray::owned(std::move(out));
}

// Points of an implicit grid as Float64 triples.
template <class Source>
DataArray materialize_points(const Source& source) {
  std::vector<double> xyz(source.point_count() * 3);
  for_each_chunk(IndexRange{0, source.point_count()}, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3d p = source.point(static_cast<std::int64_t>(i));
      xyz[3 * i] = p.x;
      xyz[3 * i + 1] = p.y;
      xyz[3 * i + 2] = p.z;
    }
  });
  return owned_array(std::move(xyz), 3);
}

// Every cell through the source's get(), octahedra split into tetrahedra. Two passes: sizes,
// then a parallel fill at the prefix-summed positions.
template <class Id, class Source>
void expand_cells(const Source& source, bool split_octahedra, VtkCells& out) {
  const std::size_t n = source.cell_count();
  std::vector<std::size_t> first_cell(n + 1, 0), first_id(n + 1, 0);
  for_each_chunk(IndexRange{0, n}, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const CellShape shape = source.shape(i);
      const bool split = split_octahedra && shape == CellShape::Octahedron;
      first_cell[i] = split ? 4 : 1;
      first_id[i] = split ? 16 : static_cast<std::size_t>(mesh::vertex_count(shape));
    }
  });
  const std::size_t cells = exclusive_scan(first_cell);
  const std::size_t ids = exclusive_scan(first_id);
  std::vector<Id> connectivity(ids), offsets(cells);
  std::vector<std::uint8_t> types(cells);
  if (cells != n) out.source_cells.resize(cells);
  for_each_chunk(IndexRange{0, n}, [&](std::size_t begin, std::size_t end) {
    mesh::CellIds cell;
    for (std::size_t i = begin; i < end; ++i) {
      source.get(i, cell);
      std::size_t c = first_cell[i], at = first_id[i];
      auto emit = [&](CellShape shape, auto&& id_of, int count) {
        for (int k = 0; k < count; ++k) connectivity[at++] = static_cast<Id>(id_of(k));
        types[c] = static_cast<std::uint8_t>(shape);
        offsets[c] = static_cast<Id>(at);
        if (!out.source_cells.empty()) out.source_cells[c] = i;
        ++c;
      };
      if (split_octahedra && cell.shape == CellShape::Octahedron) {
        for (const auto& tet : mesh::octahedron_tetrahedra)
          emit(
              CellShape::Tetra, [&](int k) { return cell.ids[tet[k]]; }, 4);
      } else {
        emit(
            cell.shape, [&](int k) { return cell.ids[k]; }, cell.count);
      }
    }
  });
  out.connectivity = DataArray::owned(std::move(connectivity));
  out.offsets = DataArray::owned(std::move(offsets));
  out.types = DataArray::owned(std::move(types));
}

VtkCells export_unstructured(const mesh::UnstructuredMesh& m, bool has_octahedra) {
  VtkCells out;
  out.points = m.points();
  if (has_octahedra) {
    // Four tetrahedra (16 ids) for an octahedron's 6 ids: at most three times as many ids.
    const bool narrow = m.connectivity().dtype() == DType::Int32 &&
                        m.connectivity().size() <= std::numeric_limits<std::int32_t>::max() / 3;
    m.visit_cells([&](const auto& source) {
      if (narrow)
        expand_cells<std::int32_t>(source, true, out);
      else
        expand_cells<std::int64_t>(source, true, out);
    });
    return out;
  }
  out.connectivity = m.connectivity();
  if (const auto shape = m.single_shape()) {
    const int per_cell = mesh::vertex_count(*shape);
    out.offsets = m.connectivity().dtype() == DType::Int32 ? regular_offsets<std::int32_t>(m.cell_count(), per_cell)
                                                           : regular_offsets<std::int64_t>(m.cell_count(), per_cell);
    out.types = DataArray::owned(std::vector<std::uint8_t>(m.cell_count(), static_cast<std::uint8_t>(*shape)));
  } else {
    out.offsets = drop_first(m.offsets());
    out.types = m.shapes();
  }
  return out;
}

}  // namespace

VtkCells export_cells(const mesh::Mesh& mesh) {
  if (const auto* unstructured = std::get_if<mesh::UnstructuredMesh>(&mesh.geometry()))
    return export_unstructured(*unstructured, mesh.shape_counts()[kOctahedron] > 0);
  // A curvilinear grid is written as its explicit cells over its own points (type kept).
  if (const auto* structured = std::get_if<mesh::StructuredGrid>(&mesh.geometry()))
    return export_unstructured(mesh::explicit_cells(*structured), false);
  VtkCells out;
  visit_cells(mesh, [&](const auto& source) {
    out.points = materialize_points(source);
    constexpr auto kInt32Max = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
    if (source.point_count() * 8 <= kInt32Max && source.cell_count() * 8 <= kInt32Max)
      expand_cells<std::int32_t>(source, false, out);
    else
      expand_cells<std::int64_t>(source, false, out);
  });
  return out;
}

DType exported_points_dtype(const mesh::Mesh& mesh) {
  // Unstructured meshes keep their points; implicit grids are materialized as Float64.
  if (const auto* unstructured = std::get_if<mesh::UnstructuredMesh>(&mesh.geometry()))
    return unstructured->points().dtype();
  if (const auto* structured = std::get_if<mesh::StructuredGrid>(&mesh.geometry()))
    return structured->points().dtype();
  return DType::Float64;
}

DataArray in_vtk_cell_order(const DataArray& data, std::span<const std::size_t> source_cells) {
  return source_cells.empty() ? data : gather_tuples(data, source_cells);
}

}  // namespace strata::io
