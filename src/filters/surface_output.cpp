#include "filters/surface_output.hpp"

#include "core/parallel.hpp"

namespace strata::filters {

DataArray gather_tuples(const DataArray& array, std::span<const std::int64_t> ids) {
  return array.visit([&](auto view) {
    using T = typename decltype(view)::value_type;
    const int nc = view.components();
    std::vector<T> out(ids.size() * static_cast<std::size_t>(nc));
    for_each(IndexRange{0, ids.size()}, [&](std::size_t i) {
      for (int c = 0; c < nc; ++c) out[i * nc + c] = view(static_cast<std::size_t>(ids[i]), c);
    });
    return DataArray::owned(std::move(out), nc);
  });
}

DataArray gather_points(const mesh::Mesh& input, const std::vector<std::int64_t>& ids) {
  std::vector<float> xyz(3 * ids.size());
  mesh::visit_cells(input, [&](const auto& source) {
    for_each(IndexRange{0, ids.size()}, [&](std::size_t i) {
      const Vec3d p = source.point(ids[i]);
      xyz[3 * i] = static_cast<float>(p.x);
      xyz[3 * i + 1] = static_cast<float>(p.y);
      xyz[3 * i + 2] = static_cast<float>(p.z);
    });
  });
  return DataArray::owned(std::move(xyz), 3);
}

void gather_point_fields(const mesh::Mesh& input, const std::vector<std::int64_t>& ids, mesh::Mesh& output) {
  for (const auto& f : input.fields().all())
    if (f.association == mesh::Association::Point)
      output.add_field({f.name, mesh::Association::Point, gather_tuples(f.data, ids)});
}

void gather_cell_fields(const mesh::Mesh& input, const std::vector<std::uint32_t>& cells, mesh::Mesh& output) {
  const std::vector<std::int64_t> ids(cells.begin(), cells.end());
  for (const auto& f : input.fields().all())
    if (f.association == mesh::Association::Cell)
      output.add_field({f.name, mesh::Association::Cell, gather_tuples(f.data, ids)});
}

std::vector<Vec3d> vertex_normal_sums(const mesh::Mesh& surface) {
  const auto& m = std::get<mesh::UnstructuredMesh>(surface.geometry());
  std::vector<Vec3d> sum(m.point_count());
  mesh::visit_cells(surface, [&](const auto& source) {
    mesh::CellIds ids;
    for (std::size_t c = 0; c < source.cell_count(); ++c) {
      source.get(c, ids);
      if (ids.shape != mesh::CellShape::Triangle) continue;
      const Vec3d a = source.point(ids.ids[0]), b = source.point(ids.ids[1]), c2 = source.point(ids.ids[2]);
      const Vec3d n = cross(b - a, c2 - a);  // |n| is twice the area: area weighting
      for (int k = 0; k < 3; ++k) sum[static_cast<std::size_t>(ids.ids[k])] += n;
    }
  });
  return sum;
}

void add_vertex_normals(mesh::Mesh& surface) {
  const std::vector<Vec3d> sum = vertex_normal_sums(surface);
  std::vector<float> normals(3 * sum.size());
  for_each(IndexRange{0, sum.size()}, [&](std::size_t v) {
    const Vec3d n = normalize(sum[v]);
    normals[3 * v] = static_cast<float>(n.x);
    normals[3 * v + 1] = static_cast<float>(n.y);
    normals[3 * v + 2] = static_cast<float>(n.z);
  });
  surface.add_field({"Normals", mesh::Association::Point, DataArray::owned(std::move(normals), 3)});
}

}  // namespace strata::filters
