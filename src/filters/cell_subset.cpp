#include "filters/cell_subset.hpp"

#include <atomic>
#include <limits>
#include <optional>

#include "filters/surface_output.hpp"

namespace strata::filters {

PointSubset compact_points(std::span<const std::uint8_t> used) {
  PointSubset out;
  const std::vector<std::uint32_t> kept = select_indices(used.size(), [&](std::size_t p) { return used[p] != 0; });
  out.ids.assign(kept.begin(), kept.end());
  out.renumber.assign(used.size(), -1);
  for_each(IndexRange{0, kept.size()}, [&](std::size_t i) { out.renumber[kept[i]] = static_cast<std::int32_t>(i); });
  return out;
}

mesh::Mesh extract_cells(const mesh::Mesh& input, std::span<const std::uint8_t> keep) {
  if (!keep.empty() && keep.size() != input.cell_count())
    fail("cell subset: mask of {} entries for {} cells", keep.size(), input.cell_count());
  if (input.point_count() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    fail("cell subset: {} points exceed 32-bit ids", input.point_count());
  const std::vector<std::uint32_t> cells =
      select_indices(input.cell_count(), [&](std::size_t c) { return keep.empty() || keep[c] != 0; });
  const std::optional<mesh::CellShape> shape = input.single_shape();

  // Count: vertices per kept cell, and which points they use.
  std::vector<std::int64_t> offsets(cells.size() + 1, 0);
  std::vector<std::uint8_t> used(input.point_count(), 0);
  mesh::visit_cells(input, [&](const auto& source) {
    for_each(IndexRange{0, cells.size()}, [&](std::size_t i) {
      mesh::CellIds ids;
      source.get(cells[i], ids);
      offsets[i] = ids.count;
      for (int k = 0; k < ids.count; ++k)
        std::atomic_ref<std::uint8_t>(used[static_cast<std::size_t>(ids.ids[k])]).store(1, std::memory_order_relaxed);
    });
  });
  const std::int64_t total = exclusive_scan(offsets);
  offsets.back() = total;
  if (total > std::numeric_limits<std::int32_t>::max()) fail("cell subset: {} cell vertices exceed 32-bit ids", total);
  const PointSubset points = compact_points(used);

  // Fill.
  std::vector<std::int32_t> connectivity(static_cast<std::size_t>(total));
  std::vector<std::uint8_t> shapes(shape ? 0 : cells.size());
  mesh::visit_cells(input, [&](const auto& source) {
    for_each(IndexRange{0, cells.size()}, [&](std::size_t i) {
      mesh::CellIds ids;
      source.get(cells[i], ids);
      if (!shape) shapes[i] = static_cast<std::uint8_t>(ids.shape);
      for (int k = 0; k < ids.count; ++k)
        connectivity[static_cast<std::size_t>(offsets[i]) + k] = points.renumber[static_cast<std::size_t>(ids.ids[k])];
    });
  });
  DataArray xyz = gather_points(input, points.ids);
  DataArray conn = DataArray::owned(std::move(connectivity));
  mesh::Mesh out = shape ? mesh::Mesh(mesh::UnstructuredMesh(xyz, *shape, conn))
                         : mesh::Mesh(mesh::UnstructuredMesh(
                               xyz, DataArray::owned(std::move(shapes)),
                               DataArray::owned(std::vector<std::int32_t>(offsets.begin(), offsets.end())), conn));
  gather_point_fields(input, points.ids, out);
  gather_cell_fields(input, cells, out);
  return out;
}

}  // namespace strata::filters
