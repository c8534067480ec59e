#include "io/piece_merge.hpp"

#include <limits>

#include "core/parallel.hpp"
#include "io/array_ops.hpp"
#include "io/piece_weld.hpp"

namespace strata::io {
namespace {

using mesh::CellShape;
using mesh::UnstructuredMesh;

bool is_empty(const MeshPiece& piece) { return piece.cells.point_count() == 0 && piece.cells.cell_count() == 0; }

// Connectivity of all pieces, each piece's ids shifted by the points before it.
template <class Id>
std::vector<Id> joined_connectivity(const std::vector<const MeshPiece*>& pieces) {
  std::size_t total = 0;
  for (const auto* piece : pieces) total += piece->cells.connectivity().size();
  std::vector<Id> out(total);
  std::size_t at = 0;
  Id base = 0;
  for (const auto* piece : pieces) {
    piece->cells.connectivity().visit([&](auto view) {
      for_each_chunk(IndexRange{0, view.size()}, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) out[at + i] = static_cast<Id>(view(i)) + base;
      });
    });
    at += piece->cells.connectivity().size();
    base += static_cast<Id>(piece->cells.point_count());
  }
  return out;
}

// strata offsets (cell count + 1 entries) of all pieces, each shifted by the ids before it.
template <class Id>
std::vector<Id> joined_offsets(const std::vector<const MeshPiece*>& pieces, std::size_t cells) {
  std::vector<Id> out(cells + 1);
  std::size_t first = 0;
  Id base = 0;
  for (const auto* piece : pieces) {
    const UnstructuredMesh& m = piece->cells;
    const std::size_t n = m.cell_count();
    if (const auto shape = m.single_shape()) {
      const auto count = static_cast<Id>(mesh::vertex_count(*shape));
      for_each_chunk(IndexRange{0, n}, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) out[first + i] = base + static_cast<Id>(i) * count;
      });
    } else {
      m.offsets().visit([&](auto view) {
        for_each_chunk(IndexRange{0, n}, [&](std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i) out[first + i] = base + static_cast<Id>(view(i));
        });
      });
    }
    first += n;
    base += static_cast<Id>(m.connectivity().size());
  }
  out[cells] = base;
  return out;
}

std::vector<std::uint8_t> joined_shapes(const std::vector<const MeshPiece*>& pieces, std::size_t cells) {
  std::vector<std::uint8_t> out(cells);
  std::size_t first = 0;
  for (const auto* piece : pieces) {
    const UnstructuredMesh& m = piece->cells;
    if (const auto shape = m.single_shape()) {
      std::fill_n(out.begin() + static_cast<std::ptrdiff_t>(first), m.cell_count(), static_cast<std::uint8_t>(*shape));
    } else {
      const auto view = m.shapes().view<std::uint8_t>();
      for (std::size_t i = 0; i < view.size(); ++i) out[first + i] = view(i);
    }
    first += m.cell_count();
  }
  return out;
}

template <class Id>
UnstructuredMesh join_cells(const std::vector<const MeshPiece*>& pieces, DataArray points) {
  std::size_t cells = 0;
  std::optional<CellShape> common = pieces.front()->cells.single_shape();
  for (const auto* piece : pieces) {
    cells += piece->cells.cell_count();
    if (piece->cells.single_shape() != common) common.reset();
  }
  DataArray connectivity = DataArray::owned(joined_connectivity<Id>(pieces));
  if (common) return UnstructuredMesh(std::move(points), *common, std::move(connectivity));
  return UnstructuredMesh(std::move(points), DataArray::owned(joined_shapes(pieces, cells)),
                          DataArray::owned(joined_offsets<Id>(pieces, cells)), std::move(connectivity));
}

const mesh::Field* find_field(const MeshPiece& piece, const mesh::Field& like) {
  for (const auto& field : piece.fields)
    if (field.name == like.name && field.association == like.association) return &field;
  return nullptr;
}

// Every piece must carry the first piece's fields, with the same types, and no others.
void check_fields(const std::vector<const MeshPiece*>& pieces) {
  const MeshPiece& first = *pieces.front();
  for (const auto* piece : pieces) {
    if (piece->fields.size() != first.fields.size())
      fail_at(piece->where, "has {} point and cell fields but the first piece has {}", piece->fields.size(),
              first.fields.size());
    for (const auto& field : first.fields) {
      const mesh::Field* other = find_field(*piece, field);
      if (!other)
        fail_at(piece->where, "lacks the {} field '{}' of the first piece", mesh::association_name(field.association),
                field.name);
      if (other->data.dtype() != field.data.dtype() || other->data.components() != field.data.components())
        fail_at(piece->where, "field '{}' is {} x {} here but {} x {} in the first piece", field.name,
                dtype_name(other->data.dtype()), other->data.components(), dtype_name(field.data.dtype()),
                field.data.components());
    }
  }
}

}  // namespace

mesh::Mesh merge_pieces(std::vector<MeshPiece> pieces) {
  std::vector<const MeshPiece*> used;
  for (const auto& piece : pieces)
    if (!is_empty(piece)) used.push_back(&piece);
  if (used.size() <= 1) {
    MeshPiece& only = used.empty() ? pieces.front() : pieces[static_cast<std::size_t>(used.front() - pieces.data())];
    mesh::Mesh mesh(std::move(only.cells));
    for (auto& field : only.fields) mesh.add_field(std::move(field));
    return mesh;
  }
  check_fields(used);

  bool wide_points = false, wide_ids = false;
  std::size_t points = 0, ids = 0;
  std::vector<DataArray> point_parts;
  std::vector<std::size_t> starts{0};
  for (const auto* piece : used) {
    wide_points |= piece->cells.points().dtype() == DType::Float64;
    wide_ids |= piece->cells.connectivity().dtype() == DType::Int64;
    points += piece->cells.point_count();
    ids += piece->cells.connectivity().size();
    point_parts.push_back(piece->cells.points());
    starts.push_back(points);
  }
  constexpr auto kInt32Max = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  wide_ids |= points > kInt32Max || ids > kInt32Max;
  DataArray joined_points = concat_arrays(point_parts, wide_points ? DType::Float64 : DType::Float32, 3);
  mesh::Mesh mesh(wide_ids ? join_cells<std::int64_t>(used, std::move(joined_points))
                           : join_cells<std::int32_t>(used, std::move(joined_points)));

  for (const auto& field : used.front()->fields) {
    std::vector<DataArray> parts;
    for (const auto* piece : used) parts.push_back(find_field(*piece, field)->data);
    mesh.add_field(
        mesh::Field{field.name, field.association, concat_arrays(parts, field.data.dtype(), field.data.components())});
  }
  return weld_piece_points(std::move(mesh), starts);
}

}  // namespace strata::io
