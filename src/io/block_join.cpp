#include "io/block_join.hpp"

#include <limits>

#include "core/error.hpp"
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

}  // namespace

mesh::Mesh join_blocks(const std::vector<mesh::Mesh>& blocks) {
  if (blocks.empty()) fail("multiblock: no blocks to join");
  std::vector<DataArray> points;
  bool single = true;
  CellArrays cells;
  std::vector<std::int32_t> block_ids;
  std::int64_t base = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    points.push_back(block_points(blocks[b]));
    single = single && points.back().dtype() == DType::Float32;
    mesh::visit_cells(blocks[b], [&](const auto& source) {
      mesh::CellIds ids;
      std::array<std::int64_t, mesh::kMaxCellVertices> shifted{};
      for (std::size_t c = 0; c < source.cell_count(); ++c) {
        source.get(c, ids);
        for (int k = 0; k < ids.count; ++k) shifted[static_cast<std::size_t>(k)] = base + ids.ids[static_cast<std::size_t>(k)];
        cells.add(ids.shape, std::span<const std::int64_t>(shifted.data(), static_cast<std::size_t>(ids.count)));
      }
    });
    block_ids.insert(block_ids.end(), blocks[b].cell_count(), static_cast<std::int32_t>(b));
    base += static_cast<std::int64_t>(blocks[b].point_count());
  }
  const DType point_type = single ? DType::Float32 : DType::Float64;
  mesh::Mesh joined(make_unstructured(concat_arrays(points, point_type, 3), std::move(cells)));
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
