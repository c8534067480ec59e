#include "io/block_join.hpp"

#include <limits>
#include <optional>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/array_ops.hpp"
#include "io/cell_arrays.hpp"
#include "io/owned_array.hpp"

namespace strata::io {
namespace {

// A block's points as an array: the mesh's own where it has one, computed (Float64) else.
DataArray block_points(const mesh::Mesh& block) {
  if (const auto* u = std::get_if<mesh::UnstructuredMesh>(&block.geometry())) return u->points();
  if (const auto* s = std::get_if<mesh::StructuredGrid>(&block.geometry())) return s->points();
  std::vector<double> xyz(3 * block.point_count());
  mesh::visit_cells(block, [&](const auto& source) {
    for (std::size_t i = 0; i < source.point_count(); ++i) {
      const Vec3d p = source.point(static_cast<std::int64_t>(i));
      xyz[3 * i] = p.x, xyz[3 * i + 1] = p.y, xyz[3 * i + 2] = p.z;
    }
  });
  return owned_array(std::move(xyz), 3);
}

// The field of every block named like `field`, or an empty list when some block lacks it.
std::vector<DataArray> common_field(const std::vector<mesh::Mesh>& blocks, const mesh::Field& field) {
  std::vector<DataArray> parts;
  for (const auto& block : blocks) {
    const mesh::Field* f = block.fields().find(field.name, field.association);
    if (!f || f->data.components() != field.data.components()) return {};
    parts.push_back(f->data);
  }
  return parts;
}

// The blocks' cells as one array of Int32 ids when every block holds cells of one and the same
// shape with Int32 ids (a multiblock of one solver's pieces): each block's ids shifted by
// the points before it, in parallel, without going through CellArrays. Null otherwise.
std::optional<mesh::UnstructuredMesh> join_single_shape(const std::vector<mesh::Mesh>& blocks, DataArray points) {
  std::optional<mesh::CellShape> shape;
  std::size_t total = 0, point_total = 0;
  for (const auto& block : blocks) {
    const auto* u = std::get_if<mesh::UnstructuredMesh>(&block.geometry());
    if (!u || !u->single_shape() || (shape && *shape != *u->single_shape()) || u->connectivity().dtype() != DType::Int32)
      return std::nullopt;
    shape = u->single_shape();
    total += u->connectivity().size();
    point_total += u->point_count();
  }
  if (point_total > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) return std::nullopt;
  // Written in place at its final size (no zero-fill first: see concat_arrays).
  std::span<std::byte> bytes;
  DataArray joined = uninitialized_array(DType::Int32, total, 1, bytes);
  auto* ids = reinterpret_cast<std::int32_t*>(bytes.data());
  std::size_t at = 0;
  std::int32_t base = 0;
  for (const auto& block : blocks) {
    const auto& u = std::get<mesh::UnstructuredMesh>(block.geometry());
    const auto view = u.connectivity().view<std::int32_t>();
    for_each(IndexRange{0, view.size()}, [&](std::size_t i) { ids[at + i] = base + view(i); });
    at += view.size();
    base += static_cast<std::int32_t>(u.point_count());
  }
  return mesh::UnstructuredMesh(std::move(points), *shape, std::move(joined));
}

}  // namespace

mesh::Mesh join_blocks(const std::vector<mesh::Mesh>& blocks) {
  if (blocks.empty()) fail("multiblock: no blocks to join");
  std::vector<DataArray> points;
  bool single = true;
  for (const auto& block : blocks) {
    points.push_back(block_points(block));
    single = single && points.back().dtype() == DType::Float32;
  }
  const DType point_type = single ? DType::Float32 : DType::Float64;
  const DataArray joined_points = concat_arrays(points, point_type, 3);
  std::optional<mesh::UnstructuredMesh> fast = join_single_shape(blocks, joined_points);
  CellArrays cells;
  std::vector<std::int32_t> block_ids;
  std::int64_t base = 0;
  // Room for every block's cells at once: growing by doubling copied them over and over.
  std::size_t cell_total = 0, id_total = 0;
  for (const auto& block : blocks) {
    cell_total += block.cell_count();
    if (fast) continue;
    mesh::visit_cells(block, [&](const auto& source) {
      mesh::CellIds ids;
      for (std::size_t c = 0; c < source.cell_count(); ++c) {
        source.get(c, ids);
        id_total += static_cast<std::size_t>(ids.count);
      }
    });
  }
  cells.shapes.reserve(cell_total);
  cells.offsets.reserve(cell_total + 1);
  cells.connectivity.reserve(id_total);
  block_ids.reserve(cell_total);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    block_ids.insert(block_ids.end(), blocks[b].cell_count(), static_cast<std::int32_t>(b));
    if (fast) continue;
    mesh::visit_cells(blocks[b], [&](const auto& source) {
      mesh::CellIds ids;
      std::array<std::int64_t, mesh::kMaxCellVertices> shifted{};
      for (std::size_t c = 0; c < source.cell_count(); ++c) {
        source.get(c, ids);
        for (int k = 0; k < ids.count; ++k) shifted[static_cast<std::size_t>(k)] = base + ids.ids[static_cast<std::size_t>(k)];
        cells.add(ids.shape, std::span<const std::int64_t>(shifted.data(), static_cast<std::size_t>(ids.count)));
      }
    });
    base += static_cast<std::int64_t>(blocks[b].point_count());
  }
  mesh::Mesh joined(fast ? std::move(*fast) : make_unstructured(joined_points, std::move(cells)));
  for (const auto& field : blocks[0].fields().all()) {
    if (field.association == mesh::Association::Global) {
      joined.add_field(field);
      continue;
    }
    if (field.name == kBlockIdField && field.association == mesh::Association::Cell) continue;
    const std::vector<DataArray> parts = common_field(blocks, field);
    if (parts.empty()) continue;  // not in every block: dropped, as ParaView's Merge Blocks does
    joined.add_field({field.name, field.association, concat_arrays(parts, field.data.dtype(), field.data.components())});
  }
  joined.add_field({kBlockIdField, mesh::Association::Cell, owned_array(std::move(block_ids))});
  for (const auto& block : blocks)
    for (const auto& array : block.fields().set_aside()) joined.fields().set_aside(array);
  return joined;
}

}  // namespace strata::io
