#include "parallel/migrate.hpp"

#include <algorithm>
#include <numeric>

#include "core/error.hpp"
#include "parallel/distribute_assemble.hpp"
#include "parallel/piece_codec.hpp"

namespace strata::parallel {
namespace {

// Arrays of one element type and component count, one after the other.
DataArray concatenate(const std::vector<const DataArray*>& arrays, const std::string& what) {
  const DataArray& first = *arrays.front();
  for (const DataArray* a : arrays)
    if (a->dtype() != first.dtype() || a->components() != first.components())
      fail("migrate: {} is {} x {} in one piece and {} x {} in another", what, dtype_name(first.dtype()),
           first.components(), dtype_name(a->dtype()), a->components());
  return dispatch_dtype(first.dtype(), [&](auto tag) {
    using T = decltype(tag);
    std::vector<T> out;
    for (const DataArray* a : arrays) {
      const auto v = a->to_vector<T>();
      out.insert(out.end(), v.begin(), v.end());
    }
    return DataArray::owned(std::move(out), first.components());
  });
}

}  // namespace

LocalPiece subset_piece(const LocalPiece& piece, std::span<const std::int64_t> cells) {
  const std::size_t npoints = piece.mesh.point_count();
  std::vector<std::int32_t> local(npoints, -1);
  LocalPiece out;
  mesh::visit_cells(piece.mesh, [&](const auto& s) {
    mesh::CellIds ids;
    for (std::int64_t c : cells) {
      s.get(static_cast<std::size_t>(c), ids);
      for (int k = 0; k < ids.count; ++k) local[static_cast<std::size_t>(ids.ids[k])] = 0;
    }
  });
  std::vector<std::int64_t> points;
  for (std::size_t q = 0; q < npoints; ++q)
    if (local[q] == 0)
      local[q] = static_cast<std::int32_t>(points.size()), points.push_back(static_cast<std::int64_t>(q));
  out.mesh = detail::assemble_cells(
      piece.mesh, cells, [&](std::int64_t q) { return local[static_cast<std::size_t>(q)]; },
      detail::select_points(piece.mesh, points));
  detail::copy_fields(piece.mesh, points, cells, out.mesh);
  for (std::int64_t c : cells) out.global_cells.push_back(piece.global_cells[static_cast<std::size_t>(c)]);
  for (std::int64_t q : points) out.global_points.push_back(piece.global_points[static_cast<std::size_t>(q)]);
  return out;
}

LocalPiece join_pieces(const std::vector<LocalPiece>& pieces) {
  if (pieces.empty()) fail("migrate: nothing to join");
  if (pieces.size() == 1) return pieces[0];
  // One pool: points and cells of every piece one after the other.
  std::vector<const DataArray*> points;
  std::vector<std::uint8_t> shapes;
  std::vector<std::int64_t> offsets{0}, connectivity, cell_ids, point_ids;
  for (const LocalPiece& p : pieces) {
    // Pieces are built by assemble_cells, which makes every kind (uniform, structured and
    // shell grids too) explicit: a piece is always unstructured.
    points.push_back(&std::get<mesh::UnstructuredMesh>(p.mesh.geometry()).points());
    const auto base = static_cast<std::int64_t>(point_ids.size());
    mesh::visit_cells(p.mesh, [&](const auto& s) {
      mesh::CellIds ids;
      for (std::size_t c = 0; c < s.cell_count(); ++c) {
        s.get(c, ids);
        shapes.push_back(static_cast<std::uint8_t>(ids.shape));
        for (int k = 0; k < ids.count; ++k) connectivity.push_back(base + ids.ids[k]);
        offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
      }
    });
    cell_ids.insert(cell_ids.end(), p.global_cells.begin(), p.global_cells.end());
    point_ids.insert(point_ids.end(), p.global_points.begin(), p.global_points.end());
  }
  mesh::Mesh pool(mesh::UnstructuredMesh(concatenate(points, "the points"), DataArray::owned(std::move(shapes)),
                                         DataArray::owned(std::move(offsets)),
                                         DataArray::owned(std::move(connectivity))));
  for (const mesh::Field& f : pieces[0].mesh.fields().all()) {
    if (f.association == mesh::Association::Global) {
      pool.add_field(f);
      continue;
    }
    std::vector<const DataArray*> parts;
    for (const LocalPiece& p : pieces) {
      const mesh::Field* g = p.mesh.fields().find(f.name, f.association);
      if (!g) fail("migrate: field '{}' is missing from a piece", f.name);
      parts.push_back(&g->data);
    }
    pool.add_field({f.name, f.association, concatenate(parts, fmt::format("field '{}'", f.name))});
  }
  // Cells by global id; each global point once (its first copy), by global id.
  std::vector<std::int64_t> cells(cell_ids.size());
  std::iota(cells.begin(), cells.end(), 0);
  std::stable_sort(cells.begin(), cells.end(), [&](std::int64_t a, std::int64_t b) {
    return cell_ids[static_cast<std::size_t>(a)] < cell_ids[static_cast<std::size_t>(b)];
  });
  std::vector<std::int64_t> order(point_ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    return point_ids[static_cast<std::size_t>(a)] < point_ids[static_cast<std::size_t>(b)];
  });
  LocalPiece out;
  std::vector<std::int64_t> firsts;
  std::vector<std::int32_t> local(point_ids.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto q = static_cast<std::size_t>(order[i]);
    if (i == 0 || point_ids[q] != point_ids[static_cast<std::size_t>(order[i - 1])]) {
      firsts.push_back(order[i]);
      out.global_points.push_back(point_ids[q]);
    }
    local[q] = static_cast<std::int32_t>(firsts.size() - 1);
  }
  out.mesh = detail::assemble_cells(
      pool, cells, [&](std::int64_t q) { return local[static_cast<std::size_t>(q)]; },
      detail::select_points(pool, firsts));
  detail::copy_fields(pool, firsts, cells, out.mesh);
  for (std::int64_t c : cells) out.global_cells.push_back(cell_ids[static_cast<std::size_t>(c)]);
  return out;
}

LocalPiece migrate(const Communicator& comm, const LocalPiece& piece, const Partition& partition) {
  const int p = comm.size();
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
  collectively(comm, [&] {
    if (partition.part.size() != piece.mesh.cell_count())
      fail("migrate: partition of {} cells for a piece of {} cells", partition.part.size(), piece.mesh.cell_count());
    if (partition.parts != p) fail("migrate: a partition into {} parts for {} ranks", partition.parts, p);
    std::vector<std::vector<std::int64_t>> cells(static_cast<std::size_t>(p));
    for (std::size_t c = 0; c < partition.part.size(); ++c) {
      const std::int32_t to = partition.part[c];
      if (to < 0 || to >= p) fail("migrate: cell {} assigned to rank {} of {}", c, to, p);
      cells[static_cast<std::size_t>(to)].push_back(static_cast<std::int64_t>(c));
    }
    for (int r = 0; r < p; ++r)
      out[static_cast<std::size_t>(r)] = encode_piece(subset_piece(piece, cells[static_cast<std::size_t>(r)]));
  });
  const auto in = comm.alltoall(out);
  LocalPiece joined = collectively(comm, [&] {
    std::vector<LocalPiece> received;
    for (const auto& bytes : in) received.push_back(decode_piece(bytes));
    return join_pieces(received);
  });
  find_interfaces(comm, joined);
  return joined;
}

}  // namespace strata::parallel
